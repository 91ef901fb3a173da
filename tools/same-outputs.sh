#!/usr/bin/env bash
# Byte-for-byte outputs of a bench binary, for a change that must not move any bit (a speed-up):
#   tools/same-outputs.sh make  REF_DIR [BIN]   run BIN on the reference scenarios, keep their outputs in REF_DIR
#   tools/same-outputs.sh check REF_DIR [BIN]   run BIN again and compare summary.json and run.lcmlog with REF_DIR's
# BIN defaults to build/bin/lgc-bench. Make the references with the binary before the change
# (a worktree of the older commit), check with the one after. Exit 1 on any difference.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${1:?usage: tools/same-outputs.sh make|check REF_DIR [BIN]}"
ref="${2:?usage: tools/same-outputs.sh make|check REF_DIR [BIN]}"
bin="${3:-$here/build/bin/lgc-bench}"
# The default bench run, the ascent, the rendezvous chain, the retrieval, a landing and an abort chain.
scenarios=(default.yaml r446/fig6_8.yaml r446/chain_fig7_34.yaml r446/retrieval_equal_period.yaml
           r446/landing_hohmann.yaml r446/abort_chain_hohmann_300.yaml)
case "$mode" in
  make) root="$ref"; mkdir -p "$root" ;;
  check) root="$(mktemp -d)"; trap 'rm -rf "$root"' EXIT ;;
  *) echo "tools/same-outputs.sh: mode must be make or check" >&2; exit 2 ;;
esac
bad=0
for s in "${scenarios[@]}"; do
  name="$(echo "$s" | tr '/.' '__')"
  rm -rf "${root:?}/$name"
  if ! "$bin" run "$here/scenarios/$s" --out "$root/$name" >/dev/null 2>"$root/$name.err"; then
    echo "run failed: $s"; tail -3 "$root/$name.err"; bad=1; continue
  fi
  [ "$mode" = check ] || continue
  for f in summary.json run.lcmlog; do
    if cmp -s "$ref/$name/$f" "$root/$name/$f"; then echo "same    $s $f"; else echo "differs $s $f"; bad=1; fi
  done
done
exit $bad
