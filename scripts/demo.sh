#!/usr/bin/env bash
# Sets up, builds and runs the main job on the bundled demo paintings, writing into out/
# (the README's first command): each demo input script is replayed into a painting with
# its embedding report, stats, OBJ curves and glTF ribbons, then rendered as a still and a
# turntable.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
# Only what the main job runs: the `overcoat` command (with the renderer it links), not the
# tests, the app, the bench or the Python module; scripts/test.sh builds the rest in the
# same folder.
cmake --build build -j"$(nproc)" --target overcoat

OUT=${1:-out}
mkdir -p "$OUT"
CLI=./build/src/cli/overcoat

for demo in tree creature head; do
  input=data/demos/$demo/input.json
  painting=$OUT/$demo.json
  "$CLI" paint "$input" -o "$painting" --report "$OUT/$demo.report.json"
  "$CLI" stats "$painting" --json > "$OUT/$demo.stats.json"
  "$CLI" export "$painting" --format obj -o "$OUT/$demo.curves.obj"
  "$CLI" export "$painting" --format gltf -o "$OUT/$demo.glb" --with-proxies
  # Stills and turntables need the renderer; report clearly if it fails rather than
  # hiding the paintings already written.
  if "$CLI" render "$painting" -o "$OUT/$demo.png" --fit 0.9; then
    "$CLI" turntable "$painting" -o "$OUT/${demo}_turntable" --frames 36 --size 640x360
  else
    echo "demo: rendering $painting failed; the painting and report are in $OUT" >&2
    exit 1
  fi
  echo "demo: $demo -> $painting, $OUT/$demo.png, $OUT/${demo}_turntable/"
done
