#!/usr/bin/env bash
# Install every build and tool dependency of mpsfsi from Debian 12 packages.
# Idempotent: packages already present are left as they are. Needs root (or sudo).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libomp-dev
  clang-14 libclang-rt-14-dev    # clang, libFuzzer and its sanitizer runtimes: tools/fuzz.sh, tools/tsan.sh
  libnanoflann-dev
  libhdf5-dev
  libvtk9-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libtomlplusplus-dev
  libcli11-dev
  libhypre-dev
  python3 python3-matplotlib python3-h5py python3-numpy
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
