#!/usr/bin/env bash
# Builds SUNDIALS 6.4.1 with optimisation into .deps/sundials (idempotent: a stamp file says it
# is there), from the very source Debian's libsundials-dev 6.4.1+dfsg1-3 is built from.
#
# Why: Debian's rules pass -DCMAKE_C_FLAGS=-fcommon, which replaces dpkg's -O2, so every
# libsundials_* of the package is compiled at -O0 (objdump shows each local spilled to the
# stack). The truth's integrators spent about 30 % of a whole-chain run inside CVODE and ARKODE
# (docs/montecarlo.md, "Speed of one run"). The same C source at -O2, with no floating-point
# contraction, performs the same IEEE operations in the same order: the bench's outputs are
# byte-identical to those built against Debian's library (tools/same-outputs.sh, six scenarios).
#
# Debian's five patches touch only CMake files and Fortran tests, none of the C sources; the
# .orig tarball is built with the bench's own patches (tools/deps/patches: each says why its
# result is the same bits). The library and its C headers come from one tree, so the bench never
# mixes this build's headers with the package's.
#
# On failure (no network) it says so and returns 0: CMakeLists.txt then uses Debian's package,
# which gives the same results, slower.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
prefix="${LGCB_SUNDIALS_PREFIX:-$here/.deps/sundials}"
version="6.4.1+dfsg1"
tarball="sundials_${version}.orig.tar.xz"
sha256="c61157f1d4be06c704bea40cb131eb63ba2dada161989071604d0a0959cdf04a"  # from the -3 .dsc
url="${LGCB_DEBIAN_POOL:-http://deb.debian.org/debian}/pool/main/s/sundials/$tarball"
patches=("$here"/tools/deps/patches/*.patch)
stamp="$prefix/.built-$version-O2-$(cat "${patches[@]}" | sha256sum | cut -c1-12)"

[ -f "$stamp" ] && exit 0

work="$here/.deps/sundials-src"
rm -rf "$work" && mkdir -p "$work"
fail() { echo "sundials: $1; the build uses Debian's libsundials-dev (same results, slower)" >&2; exit 0; }

echo "sundials: building $version at -O2 into $prefix (once)"
curl -sSfL --retry 3 -o "$work/$tarball" "$url" || fail "could not download $url"
echo "$sha256  $work/$tarball" | sha256sum -c --quiet - || fail "$tarball does not match its sha256"
tar -xf "$work/$tarball" -C "$work"
src="$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'sundials-*' | head -1)"
[ -n "$src" ] || fail "no source tree in $tarball"
for p in "${patches[@]}"; do
  patch -s -p1 -d "$src" <"$p" || fail "$(basename "$p") does not apply"
done

# Only what the truth uses: CVODE and ARKODE (each archive carries the serial N_Vector, the dense
# linear solver and the nonlinear solvers), static and position-independent, double precision and
# 64-bit indices as Debian's package (its sundials_config.h).
jobs="${LGCB_JOBS:-$(nproc)}"
rm -rf "$prefix"
cmake -S "$src" -B "$work/build" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_FLAGS_RELEASE="-O2 -ffp-contract=off" \
  -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_POSITION_INDEPENDENT_CODE=ON \
  -DBUILD_SHARED_LIBS=OFF -DBUILD_STATIC_LIBS=ON \
  -DBUILD_CVODE=ON -DBUILD_ARKODE=ON -DBUILD_CVODES=OFF -DBUILD_IDA=OFF -DBUILD_IDAS=OFF \
  -DBUILD_KINSOL=OFF -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF \
  -DSUNDIALS_PRECISION=DOUBLE -DSUNDIALS_INDEX_SIZE=64 >"$work/configure.log" 2>&1 \
  || fail "configure failed (see $work/configure.log)"
cmake --build "$work/build" -j "$jobs" >"$work/build.log" 2>&1 || fail "build failed"
cmake --install "$work/build" >/dev/null 2>&1 || fail "install failed"
touch "$stamp"
rm -rf "$work"
echo "sundials: ok ($prefix)"
