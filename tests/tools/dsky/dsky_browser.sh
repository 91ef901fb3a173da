#!/usr/bin/env bash
# The browser DSKY in headless chromium (dsky_browser_check.py). Fails with the reason when the
# venv, websockets or the Python types are missing: it never skips.
# Usage: dsky_browser.sh BUILD_DIR SOURCE_DIR ARTIFACTS_DIR fake|bench
set -euo pipefail
build="$1"; src="$2"; out="$3"; against="$4"
py="$src/.venv/bin/python"
[ -x "$py" ] || { echo "FAIL: no venv at $src/.venv: run tools/setup.sh"; exit 1; }
"$py" -c 'import websockets, lcm' || { echo "FAIL: the venv lacks websockets or lcm: run tools/setup.sh"; exit 1; }
[ -f "$build/lcmtypes/python/lgcb/dsky_display_t.py" ] || { echo "FAIL: no Python types in $build/lcmtypes/python"; exit 1; }
rm -rf "$out"
exec "$py" "$src/tests/tools/dsky/dsky_browser_check.py" --build "$build" --src "$src" --out "$out" --against "$against"
