#!/usr/bin/env bash
# Installs every build, test and run dependency of OverCoat-VDB from Debian's archive.
# Idempotent and non-interactive: packages already present are skipped by apt itself.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config ninja-build
  libopenvdb-dev libboost-iostreams-dev libtbb-dev libblosc-dev
  libembree-dev libassimp-dev libeigen3-dev liblbfgspp-dev
  nlohmann-json3-dev libcli11-dev libstb-dev
  catch2
  libglfw3-dev libxi-dev libglm-dev libimgui-dev libosmesa6-dev libgl-dev libegl-dev
  xvfb xauth
  libcgal-dev libgmp-dev libmpfr-dev gnuplot-nox jq
  clang libclang-rt-14-dev
  python3 python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
  assimp-testmodels
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
