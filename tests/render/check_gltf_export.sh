#!/usr/bin/env bash
# Exports the sphere-tools painting and the head demo (525 sculpts, 7,421 strokes) to glTF
# binary and reads them back with Khronos' glTF-Validator and three.js's GLTFLoader
# (scripts/check_gltf.mjs), and with Blender's importer where Blender is installed. Exit 2 (CTest: skipped) when Node.js or they are not installed.
#   check_gltf_export.sh OVERCOAT_CLI SOURCE_DIR
set -euo pipefail
cli="$1" src="$2"
command -v node > /dev/null || { echo "no node: skipped"; exit 2; }
[ -d "$src/tools/npm/node_modules/gltf-validator" ] && [ -d "$src/tools/npm/node_modules/three" ] ||
  { echo "no gltf-validator or three in tools/npm: skipped"; exit 2; }
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
"$cli" paint "$src/data/scripts/sphere_tools.json" -o "$dir/tools.json" --quiet
"$cli" paint "$src/data/demos/head/input.json" -o "$dir/head.json" --quiet
"$cli" export "$dir/tools.json" --format gltf -o "$dir/tools.glb" --with-proxies
"$cli" export "$dir/head.json" --format gltf -o "$dir/head.glb" --with-proxies
node "$src/scripts/check_gltf.mjs" "$dir/tools.glb" "$dir/head.glb"
# Blender's importer too, where Blender is installed (not by scripts/setup.sh: it is large).
if command -v blender > /dev/null; then
  for glb in "$dir/tools.glb" "$dir/head.glb"; do
    blender -b --factory-startup --python "$src/scripts/check_gltf_blender.py" -- "$glb" 2>&1 | grep "$glb"
    [ "${PIPESTATUS[0]}" -eq 0 ] || { echo "Blender's glTF import failed for $glb"; exit 1; }
  done
else
  echo "no blender on PATH: Blender's glTF import not checked"
fi
