#!/usr/bin/env bash
# Installs the Debian 12 packages icetank needs, only those missing (idempotent; quick when all present).
# Run as root (CI and the developer machines are root) or with sudo available.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libtbb-dev libtrilinos-kokkos-dev libembree-dev libcgal-dev libgmp-dev libmpfr-dev
  libhdf5-dev hdf5-tools catch2 libpugixml-dev libtinyobjloader-dev
  libopenmpi-dev openmpi-bin
  python3-h5py python3-matplotlib python3-numpy valgrind
  pybind11-dev python3-dev   # the Python module (apps/python, docs/python.md)
  clang libclang-rt-14-dev   # tools/sanitize.sh and tools/fuzz.sh (ASan, UBSan, libFuzzer), run by CI
  chromium
)
# --tests: also the programs the tests check our outputs with (tools/test.sh passes it): ffmpeg/ffprobe
# decode `icetank render --movie`, ParaView's pvpython reads result.xmf (issue 17). About 150 MB of
# packages, so the quick start's run command does not install them.
if [ "${1:-}" = "--tests" ]; then
  packages+=(ffmpeg paraview python3-paraview)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "icetank: installing missing Debian packages: ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
