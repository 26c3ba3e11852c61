#!/usr/bin/env bash
# Install every system dependency of spall from Debian packages (Debian 12 "bookworm").
# Run as root (or with sudo). Idempotent: packages already present are left alone.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build pkg-config git
  libfftw3-dev libgsl-dev libmatio-dev libhdf5-dev zlib1g-dev libsndfile1-dev libinih-dev libcjson-dev
  libplplot-dev plplot-driver-cairo fonts-dejavu-core
  libopenmpi-dev openmpi-bin
  clang libclang-rt-14-dev valgrind clang-format
  python3 python3-numpy python3-jsonschema python3-pytest python3-setuptools python3-pip python3-matplotlib
  octave liboctave-dev fonts-freefont-otf ghostscript
  chromium
)
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
