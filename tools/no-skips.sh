#!/usr/bin/env bash
# A skipped check is not a pass: after a ctest run, fails if any test was skipped, naming each.
# CTest counts a skip as not failed; CI (root, with every dependency installed by tools/setup.sh)
# has no reason to skip anything, so .ci/run calls this after the suite.
#   tools/no-skips.sh [BUILD_DIR]     (default build/; reads its Testing/Temporary/LastTest.log)
# A skip is a gtest "[  SKIPPED ]" (ctest's SKIP_REGULAR_EXPRESSION) or a script's "SKIP:" line
# with exit 77 (SKIP_RETURN_CODE), which the log records as passed.
set -euo pipefail
log="${1:-build}/Testing/Temporary/LastTest.log"
[ -f "$log" ] || { echo "no-skips: no ctest log at $log: run the suite first" >&2; exit 2; }
skipped=$(awk '
  /^[0-9]+\/[0-9]+ Test: / { name = $3 }
  /^Skip regular expression found in output/ || /^SKIP: / { if (!(name in seen)) { seen[name] = 1; print "  " name } }
' "$log")
if [ -n "$skipped" ]; then
  echo "no-skips: these tests were skipped (a skip is not a pass):" >&2
  echo "$skipped" >&2
  exit 1
fi
echo "no-skips: no test skipped ($(grep -c '^[0-9]*/[0-9]* Test: ' "$log") run)"
