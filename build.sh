#!/usr/bin/env bash
# Installs what Kolsky needs (Debian 12 packages, as root) and builds it in ./build (Release).
# Usage: ./build.sh   — then build/kolsky, build/tests/kolsky_tests, build/bench/kolsky_bench.
set -euo pipefail
cd "$(dirname "$0")"
packages=(g++ cmake make pkg-config git libeigen3-dev libfftw3-dev libhdf5-dev hdf5-tools catch2
          libtomlplusplus-dev libcli11-dev libpng-dev zlib1g-dev python3-matplotlib python3-h5py
          libopenmpi-dev openmpi-bin pybind11-dev python3-dev python3-numpy python3-pandas)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "build.sh: installing ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "build.sh: missing packages (${missing[*]}); run as root or install them with apt-get" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
# KOLSKY_ARCH=x86-64-v2 (or native, ...) overrides the instruction set CMake picks (see CMakeLists.txt).
cmake -S . -B build -DCMAKE_BUILD_TYPE="${KOLSKY_BUILD_TYPE:-Release}" ${KOLSKY_ARCH:+-DKOLSKY_ARCH="$KOLSKY_ARCH"} >/dev/null
cmake --build build -j"$(nproc)"
