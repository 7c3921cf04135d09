#!/usr/bin/env bash
# Installs the Debian 12 packages GreenCage builds and tests with, only when some are missing.
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config libglfw3-dev libglm-dev libimgui-dev
  libtinygltf-dev libstb-dev libspng-dev libturbojpeg0-dev nlohmann-json3-dev libosmesa6-dev libegl-dev
  python3-glad catch2 xvfb xauth fonts-dejavu-core libcli11-dev
  clang libclang-rt-14-dev llvm libcgal-dev libeigen3-dev libsuitesparse-dev libgmsh-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
