#!/usr/bin/env bash
# The README gallery: each bundled demo painted from its input script, then a still from its
# painting camera, moved so the painting fills 90% of the image (render --fit), and one
# turntable as an animated PNG (Pillow), and the head's sculpted canvas without its strokes. Writes docs/img/gallery/ (committed), and each
# demo's counts (strokes, sculpts, splats: `overcoat stats`) at the end of its README. The
# README quotes these commands under the images. Needs a build of the `overcoat` target.
#   scripts/make_gallery.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
CLI=${1:-build}/src/cli/overcoat
OUT=docs/img/gallery
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$OUT"
for demo in head creature tree; do
  "$CLI" paint "data/demos/$demo/input.json" -o "$work/$demo.json" --quiet
  "$CLI" render "$work/$demo.json" -o "$OUT/$demo.png" --fit 0.9 --size 640x400 --quiet
  readme="data/demos/$demo/README.md"
  sed -i -e '/^## Counts$/,$d' "$readme"
  sed -i -e '${/^$/d}' "$readme"
  "$CLI" stats "$work/$demo.json" --json | jq -r '"\n## Counts\n\nReplayed by `overcoat paint` (`scripts/make_gallery.sh` writes this): \(.actions) actions, \(.strokes) strokes, \(.sculpts) sculpts, \(.points) stroke points; \(.splats) splats from camera \(.splat_camera) at \(.splat_size[0])x\(.splat_size[1])."' >> "$readme"
done
# The head's canvas without its strokes: the sculpted proxy preview, front and side, where
# the 525 sculpt strokes show as the form they made.
for view in "front 0,5" "side 60,5"; do
  set -- $view
  "$CLI" render "$work/head.json" -o "$OUT/head_sculpted_$1.png" --orbit "$2" --fit 0.9 --size 320x300 \
    --show-proxies --hide-strokes --quiet
done
# A turn of the creature: 36 frames, 10 degrees apart, 0.1 s each, looping.
"$CLI" turntable "$work/creature.json" -o "$work/turn" --frames 36 --size 320x200 --quiet
/usr/bin/python3 - "$work/turn" "$OUT/creature_turntable.png" <<'PY'
import sys, pathlib
from PIL import Image
frames = [Image.open(p).convert("RGBA") for p in sorted(pathlib.Path(sys.argv[1]).glob("frame_*.png"))]
frames[0].save(sys.argv[2], save_all=True, append_images=frames[1:], duration=100, loop=0, optimize=True)
print(f"{sys.argv[2]}: {len(frames)} frames")
PY
ls -l "$OUT"
