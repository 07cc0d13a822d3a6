#!/usr/bin/env bash
# Installs the Debian packages that are missing (through sudo when not root),
# then configures and builds vtkbtf in build/. A second run only rebuilds
# what changed.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${VTKBTF_BUILD_DIR:-$ROOT/build}"

PACKAGES=(
  cmake ninja-build g++ pkg-config
  libvtk9-dev python3-vtk9 python3-numpy python3-pytest python3-tqdm
  libcgal-dev libcgal-demo libeigen3-dev libopenblas-dev
  libopenmesh-dev libflann-dev libembree-dev
  libopenexr-dev libopenimageio-dev openimageio-tools
  libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri xvfb xauth
)

missing=()
for package in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=()
  if [ "$(id -u)" -ne 0 ]; then
    SUDO=(sudo)
  fi
  "${SUDO[@]}" apt-get update
  "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${missing[@]}"
fi

if [ ! -f "$BUILD/build.ninja" ]; then
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$BUILD" -j "$(nproc)"
