#!/usr/bin/env bash
# The libFuzzer targets (tests/fuzz/), built with clang in build-fuzz/ (the main gcc build/ is
# untouched), with ASan and UBSan on every library they reach.
#   tools/fuzz.sh                      build, then the smoke: each target for a fixed number of inputs from its corpus (ctest -L fuzz; .ci/run runs it)
#   tools/fuzz.sh campaign SECONDS     build, then each target for SECONDS at nice 19, new inputs kept in build-fuzz/fuzz/
# A crash leaves build-fuzz/fuzz/crash-TARGET-*: rerun one with build-fuzz/fuzz/fuzz_TARGET FILE.
# See docs/reliability.md.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${1:-smoke}"
LGCB_WITH_CLANG=1 bash "$here/tools/setup.sh"
jobs="${LGCB_JOBS:-$(nproc)}"
dir="$here/build-fuzz"
launcher=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$here")}" CCACHE_NOHASHDIR=1
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
if [ ! -f "$dir/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S "$here" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLGCB_FUZZ=ON \
    "${launcher[@]}" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
fi
cmake --build "$dir" -j "$jobs" --target lgcb_fuzz
case "$mode" in
  smoke) ctest --test-dir "$dir" -L fuzz --output-on-failure -j "$jobs" ;;
  campaign)
    secs="${2:?usage: tools/fuzz.sh campaign SECONDS}"
    export LSAN_OPTIONS="suppressions=$here/tests/fuzz/lsan.supp"  # assimp's own leak (the file says which)
    for t in scenario set decode terrain; do
      mkdir -p "$dir/fuzz/new-$t"
      echo "== fuzz_$t: $secs s"
      ( cd "$dir/fuzz" && nice -n 19 "./fuzz_$t" -max_total_time="$secs" -timeout=20 -rss_limit_mb=2048 \
          -print_final_stats=1 -artifact_prefix="$dir/fuzz/crash-$t-" "new-$t" "$here/tests/fuzz/corpus/$t" ) \
        2>&1 | grep -E "^(stat::|==|SUMMARY|Done|INFO: Running|#[0-9]+ *DONE)" || true
    done ;;
  *) echo "usage: tools/fuzz.sh [campaign SECONDS]" >&2; exit 2 ;;
esac
