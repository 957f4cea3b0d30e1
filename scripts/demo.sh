#!/usr/bin/env bash
# Sets up, builds and runs the main job on the bundled demo data, writing into out/
# (the README's first command).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"

OUT=${1:-out}
mkdir -p "$OUT"
CLI=./build/src/cli/overcoat

# The canvas field of every bundled proxy: validation report, then the exact field sampled
# along a line through it.
for mesh in data/meshes/sphere.obj data/meshes/torus.obj data/meshes/star.obj; do
  name=$(basename "$mesh" .obj)
  "$CLI" info "$mesh" --json > "$OUT/$name.info.json"
  python3 -c "
for i in range(41): print(-2.0 + 0.1 * i, 0.05, 0.0)" > "$OUT/$name.points.txt"
  "$CLI" field "$mesh" --points "$OUT/$name.points.txt" --json > "$OUT/$name.field.json"
  echo "demo: $mesh -> $OUT/$name.info.json, $OUT/$name.field.json"
done
