#version 430 core
// Composites one tile's splats front to back with the under operator, in registers, and
// writes the result once; blended over the framebuffer (premultiplied over) that equals
// drawing the splats back to front, one blend each. A pixel stops once it is opaque to
// within half an 8-bit step: nothing behind it can change it.

#include "brush_masks.glsl"

// Per splat, as SplatRenderer writes it (32 bytes): centre (image pixels) and the brush's x
// axis over its radius; premultiplied RGBA as two unorm16x2; layer; one pixel in brush units.
struct TileSplat {
  vec4 frame;
  uvec2 rgba;
  float layer;
  float pixelInBrush;
};
layout(std430, binding = 0) readonly buffer TileSplats { TileSplat splats[]; };
layout(std430, binding = 1) readonly buffer TileEntries { uint entries[]; };

uniform float imageHeightPixels;
uniform float opaqueAlpha;  // stop compositing a pixel at this alpha

flat in uvec2 entryRange;

out vec4 fragColor;

void main() {
  // Image coordinates: origin top-left, y down (gl_FragCoord is at the pixel's centre).
  vec2 p = vec2(gl_FragCoord.x, imageHeightPixels - gl_FragCoord.y);
  vec4 sum = vec4(0.0);
  uint end = entryRange.x + entryRange.y;
  for (uint i = entryRange.x; i < end; ++i) {
    TileSplat s = splats[entries[i]];
    vec2 d = p - s.frame.xy;
    vec2 q = vec2(dot(d, s.frame.zw), dot(d, vec2(-s.frame.w, s.frame.z)));
    vec4 color = vec4(unpackUnorm2x16(s.rgba.x), unpackUnorm2x16(s.rgba.y));
    sum += (1.0 - sum.a) * brushMask(s.layer, q, s.pixelInBrush) * color;
    if (sum.a >= opaqueAlpha) break;
  }
  fragColor = sum;
}
