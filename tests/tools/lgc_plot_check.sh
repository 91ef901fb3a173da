#!/usr/bin/env bash
# tools/lgc-plot draws a run's standard plots: on the Fig. 7.34 chain (lift-off to 500 ft, about
# two seconds of wall time) it writes ascent.png, relative_motion.png and terminal_rrdot.png, each
# a real picture (not blank: many distinct colours and a dark curve over most of its width), and a
# directory without a run is refused with exit 2.
# Usage: lgc_plot_check.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"; src="$2"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
"$build/bin/lgc-bench" run "$src/scenarios/r446/chain_fig7_34.yaml" --out "$work/run" --quiet
export LGCB_PY_TYPES="$build/lcmtypes/python"
"$src/tools/lgc-plot" "$work/run" | tee "$work/written.txt"
# What was drawn, against R-446 (Fig. 7.34's chain: injection at 60,000 ft, Fig. 6.8; the terminal
# phase from 5 nm to 500 ft = 0.082 nm at -5 +/- 1 fps, 7.6.1; samples 1 s apart).
"$src/.venv/bin/python" - "$work/written.txt" <<'PY'
import re, sys
t = open(sys.argv[1]).read()
top = float(re.search(r"ascent: altitude \S+ \.\. (\S+) ft", t).group(1))
far, near, rdot = (float(x) for x in re.search(r"terminal: range (\S+) \.\. (\S+) nm, range rate at the end (\S+) fps", t).groups())
assert 59000 < top < 61000, f"ascent plot tops out at {top} ft, not ~60,000"
assert 4.9 < far < 6.0 and near < 0.1 and -6.5 < rdot < -3.5, (far, near, rdot)
PY
for f in ascent relative_motion terminal_rrdot; do
  grep -q "/$f.png$" "$work/written.txt" || { echo "FAIL: $f.png not written"; exit 1; }
done
"$src/.venv/bin/python" - "$work/run/plots" <<'PY'
import os, sys
import matplotlib.image as mpimg
import numpy as np
d = sys.argv[1]
for f in ("ascent.png", "relative_motion.png", "terminal_rrdot.png"):
    p = os.path.join(d, f)
    size = os.path.getsize(p)
    img = mpimg.imread(p)[:, :, :3]
    colours = len(np.unique((img * 255).astype(np.uint8).reshape(-1, 3), axis=0))
    dark = (img.mean(axis=2) < 0.3)
    cols_with_ink = dark.any(axis=0).mean()
    print(f"{f}: {size} bytes, {img.shape[1]}x{img.shape[0]}, {colours} colours, ink in {100 * cols_with_ink:.0f}% of columns")
    assert size > 20000, f"{f}: only {size} bytes"
    assert colours > 50, f"{f}: {colours} colours: blank or a single line"
    assert cols_with_ink > 0.5, f"{f}: dark pixels in only {cols_with_ink:.2f} of the columns"
PY
mkdir -p "$work/empty"
set +e; "$src/tools/lgc-plot" "$work/empty" 2> "$work/err.txt"; rc=$?; set -e
[ "$rc" -eq 2 ] && grep -q "no summary.json" "$work/err.txt" || { echo "FAIL: empty directory gave exit $rc: $(cat "$work/err.txt")"; exit 1; }
echo "lgc-plot: ok"
