#!/usr/bin/env bash
# Exports the sphere-tools painting and the head demo (12 sculpts, 2,304 strokes) to glTF
# binary and runs Khronos' glTF-Validator on them (scripts/validate_gltf.mjs). Exit 2
# (CTest: skipped) when Node.js or the validator is not installed.
#   validate_gltf_export.sh OVERCOAT_CLI SOURCE_DIR
set -euo pipefail
cli="$1" src="$2"
command -v node > /dev/null || { echo "no node: skipped"; exit 2; }
[ -f "$src/tools/npm/node_modules/gltf-validator/package.json" ] || { echo "no gltf-validator in tools/npm: skipped"; exit 2; }
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
"$cli" paint "$src/data/scripts/sphere_tools.json" -o "$dir/tools.json" --quiet
"$cli" paint "$src/data/demos/head/input.json" -o "$dir/head.json" --quiet
"$cli" export "$dir/tools.json" --format gltf -o "$dir/tools.glb" --with-proxies
"$cli" export "$dir/head.json" --format gltf -o "$dir/head.glb" --with-proxies
node "$src/scripts/validate_gltf.mjs" "$dir/tools.glb" "$dir/head.glb"
