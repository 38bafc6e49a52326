#!/usr/bin/env bash
# Installs what drape needs to build and test, from Debian's packages. Idempotent: does nothing when
# everything is already installed. Run as root (or with sudo available) on Debian 12.
set -euo pipefail

packages=(
  build-essential clang-14 libclang-rt-14-dev cmake ninja-build pkg-config
  nlohmann-json3-dev libcli11-dev libtinyobjloader-dev libtinygltf-dev
  libgtest-dev libgmock-dev libbenchmark-dev libbullet-dev
  libglfw3-dev libimgui-dev libepoxy-dev libegl-dev libgl1-mesa-dri libstb-dev
  xvfb xauth xdotool mesa-utils ffmpeg
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "setup: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
