#!/usr/bin/env bash
# Installs every Debian package Photic builds, tests and runs with.
# Idempotent; needs root (or sudo). See docs/dependencies.md for why each is here.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PKGS=(
  build-essential cmake ninja-build ccache pkg-config
  libopenmesh-dev libeigen3-dev libspectra-dev
  libopenimageio-dev openimageio-tools python3-imath
  libopencv-dev python3-opencv libnanoflann-dev
  libnifti-dev zlib1g-dev
  libglfw3-dev libglm-dev libimgui-dev libegl-dev libgl1-mesa-dri mesa-utils xvfb xauth
  nlohmann-json3-dev libcli11-dev libembree-dev libcairo2-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libxml2-utils fonts-dejavu-core
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
