#!/usr/bin/env bash
# Installs every build, test and run dependency of OverCoat-VDB from Debian's archive.
# Idempotent and non-interactive: packages already present are skipped by apt itself.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config ninja-build
  libopenvdb-dev libboost-iostreams-dev libtbb-dev libblosc-dev
  libembree-dev libassimp-dev libeigen3-dev liblbfgspp-dev
  nlohmann-json3-dev libcli11-dev libstb-dev libtinygltf-dev
  catch2
  libglfw3-dev libxi-dev libglm-dev libimgui-dev libosmesa6-dev libgl-dev libegl-dev
  xvfb xauth
  libcgal-dev libgmp-dev libmpfr-dev gnuplot-nox jq
  clang libclang-rt-14-dev
  python3 python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib python3-pil
  assimp-testmodels
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
else
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# Two glTF readers from the npm registry, pinned, into tools/npm (git-ignored), with the
# machine's Node.js: Khronos' glTF-Validator and three.js (its GLTFLoader). The glTF
# export's test reads the exported files with both (scripts/check_gltf.mjs). Without npm
# that test says it is skipped; nothing else needs Node.js.
cd "$(dirname "$0")/.."
npm_packages=(gltf-validator@2.0.0-dev.3.10 three@0.171.0)
npm_missing=()
for spec in "${npm_packages[@]}"; do
  name=${spec%@*} version=${spec##*@}
  grep -qs "\"version\": \"$version\"" "tools/npm/node_modules/$name/package.json" || npm_missing+=("$spec")
done
if [ ${#npm_missing[@]} -eq 0 ]; then
  echo "setup: ${npm_packages[*]} already installed in tools/npm"
elif command -v npm > /dev/null; then
  npm install --no-audit --no-fund --silent --prefix tools/npm "${npm_packages[@]}"
  echo "setup: installed ${npm_missing[*]} into tools/npm"
else
  echo "setup: no npm here: the glTF export is not read back by gltf-validator and three.js"
fi
