#version 430 core
// One point per non-empty image tile (splat_tile_binner.h): the point covers the tile's
// pixels exactly, and splat_tile.frag composites the tile's splats.

layout(location = 0) in uvec4 tile;  // tile x, tile y (image tiles, y down), first entry, entry count

uniform vec4 viewportPixels;  // (x0, y0, width, height) in image pixels: the image grown by a margin
uniform float tileSizePixels;

flat out uvec2 entryRange;  // first entry, entry count

void main() {
  vec2 centre = (vec2(tile.xy) + 0.5) * tileSizePixels;
  gl_Position = vec4(2.0 * (centre.x - viewportPixels.x) / viewportPixels.z - 1.0,
                     1.0 - 2.0 * (centre.y - viewportPixels.y) / viewportPixels.w, 0.0, 1.0);
  gl_PointSize = tileSizePixels;
  entryRange = tile.zw;
}
