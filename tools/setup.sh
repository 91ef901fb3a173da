#!/usr/bin/env bash
# One-time (idempotent) machine setup for the LGC bench: Debian packages and the Python venv.
# Quick when everything is already there: it checks before it installs.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

debs=(build-essential cmake ninja-build pkg-config curl patch
      libeigen3-dev libsundials-dev liblcm-dev liblcm-bin liblcm-java libassimp-dev libglib2.0-dev
      libgtest-dev libgmock-dev libbenchmark-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
      openjdk-17-jdk-headless xvfb libjchart2d-java iproute2 python3-venv
      chromium fonts-dejavu-core)  # the browser DSKY's test drives Debian's chromium headless (tests/tools/dsky_browser_check.py)
# The fuzz build (tools/fuzz.sh) needs clang with its libFuzzer and sanitizer runtimes.
[ -n "${LGCB_WITH_CLANG:-}" ] && debs+=(clang libomp-dev)  # SUNDIALS' CMake config asks for OpenMP

missing=()
for p in "${debs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# Python tools (log readers, plots) use PyPI's lcm in a venv of the project's own; the Monte Carlo
# driver over a Dask cluster (tools/lgc-mc) uses dask.distributed, pinned: every machine of a
# cluster needs the same version (docs/montecarlo.md).
venv="$here/.venv"
dask_version=2026.8.0
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
fi
if ! "$venv/bin/python" -c 'import lcm, numpy, yaml, matplotlib' 2>/dev/null; then
  "$venv/bin/pip" install -q --disable-pip-version-check lcm numpy pyyaml matplotlib
fi
# The browser DSKY's server (tools/lgc-dsky) and its test's DevTools client use websockets, pinned.
websockets_version=17.4
if ! "$venv/bin/python" -c "import websockets, sys; sys.exit(websockets.__version__ != '$websockets_version')" 2>/dev/null; then
  "$venv/bin/pip" install -q --disable-pip-version-check "websockets==$websockets_version"
fi
if ! "$venv/bin/python" -c "import distributed, sys; sys.exit(distributed.__version__ != '$dask_version')" 2>/dev/null; then
  "$venv/bin/pip" install -q --disable-pip-version-check "dask[distributed]==$dask_version"
fi

# SUNDIALS compiled with optimisation, from Debian's source (tools/deps/sundials.sh: why, and
# why the results are the same).
bash "$here/tools/deps/sundials.sh"

# udpm on a host with no network needs a multicast route on loopback (root only).
if [ "$(id -u)" -eq 0 ] && command -v ip >/dev/null; then
  ip link set lo up 2>/dev/null || true
  ip link set lo multicast on 2>/dev/null || true
  ip route show 224.0.0.0/4 2>/dev/null | grep -q . || ip route add 224.0.0.0/4 dev lo 2>/dev/null || true
fi
echo "setup: ok"
