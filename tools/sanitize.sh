#!/usr/bin/env bash
# The suite under sanitizers, each in a build directory of its own (the main build/ is untouched):
#   tools/sanitize.sh [asan]     ASan+UBSan: build every target in build-asan/, run the whole ctest suite
#   tools/sanitize.sh tsan       TSan: build the runner and test_udpm in build-tsan/, run the udpm and Monte Carlo tests
# Extra arguments go to ctest (e.g. -R Scenario). Any report fails the run: UBSan does not
# recover, ASan and TSan exit non-zero on their first finding. See docs/reliability.md.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
kind="${1:-asan}"
[ $# -gt 0 ] && shift
bash "$here/tools/setup.sh"
jobs="${LGCB_JOBS:-$(nproc)}"
launcher=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$here")}" CCACHE_NOHASHDIR=1
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
case "$kind" in
  asan)
    dir="$here/build-asan"
    flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
    targets=(all)
    tests=()
    # LeakSanitizer is on: a leak is a finding too.
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    ;;
  tsan)
    dir="$here/build-tsan"
    flags="-fsanitize=thread -fno-omit-frame-pointer"
    targets=(lgc-bench test_runner test_udpm)
    # The multi-process (udpm) runs and the Monte Carlo driver: the runner's own tests, and
    # test_udpm's but its whole-chain transport comparison (an hour of TSan on two cores).
    tests=(-R "Udpm|OwnProcess|MonteCarlo|^Transports\.Fig6_8|^Faults\.|^FaultConfig\.|^Isolation\.|^Peers\.|^Stop\.")
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
    ;;
  *) echo "usage: tools/sanitize.sh [asan|tsan] [ctest args...]" >&2; exit 2 ;;
esac
# The allocation-counting tests replace the allocator the sanitizer owns: left out here.
cmake -S "$here" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" -DLGCB_NO_ALLOC_TESTS=OFF \
  -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" >/dev/null
cmake --build "$dir" -j "$jobs" --target "${targets[@]}"
ctest --test-dir "$dir" --output-on-failure -j "$jobs" "${tests[@]}" "$@"
