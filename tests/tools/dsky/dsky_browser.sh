#!/usr/bin/env bash
# The browser DSKY in headless chromium: against the fake computer (dsky_browser_check.py) or
# live bench runs (dsky_bench_check.py). Fails with the reason when the
# venv, websockets or the Python types are missing: it never skips.
# Usage: dsky_browser.sh BUILD_DIR SOURCE_DIR ARTIFACTS_DIR fake|bench
set -euo pipefail
build="$1"; src="$2"; out="$3"; against="$4"
py="$src/.venv/bin/python"
[ -x "$py" ] || { echo "FAIL: no venv at $src/.venv: run tools/setup.sh"; exit 1; }
"$py" -c 'import websockets, lcm' || { echo "FAIL: the venv lacks websockets or lcm: run tools/setup.sh"; exit 1; }
[ -f "$build/lcmtypes/python/lgcb/dsky_display_t.py" ] || { echo "FAIL: no Python types in $build/lcmtypes/python"; exit 1; }
rm -rf "$out"
case "$against" in
  fake) exec "$py" "$src/tests/tools/dsky/dsky_browser_check.py" --build "$build" --src "$src" --out "$out" --against fake ;;
  bench) [ -x "$build/bin/lgc-bench" ] || { echo "FAIL: no $build/bin/lgc-bench: build the tree"; exit 1; }
         exec "$py" "$src/tests/tools/dsky/dsky_bench_check.py" --build "$build" --src "$src" --out "$out" ;;
  *) echo "FAIL: against '$against': fake or bench"; exit 1 ;;
esac
