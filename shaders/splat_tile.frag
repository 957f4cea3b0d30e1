#version 430 core
// Composites one tile's splats front to back with the under operator, in registers, and
// writes the result once; blended over the framebuffer (premultiplied over) that equals
// drawing the splats back to front, one blend each. A pixel stops once it is opaque to
// within half an 8-bit step: nothing behind it can change it.

#include "brush_masks.glsl"

// Per splat, as SplatRenderer writes it (16 bytes): the centre in image pixels, x with the
// brush layer in its 5 lowest mantissa bits (under 0.016 px below x = 4096); the brush's
// x axis over its radius as two halves (its length is one pixel in brush units); the
// premultiplied RGBA as unorm8 x 4.
struct TileSplat {
  uint xAndLayer;
  float y;
  uint axis;
  uint rgba;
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
    vec2 axis = unpackHalf2x16(s.axis);
    vec2 d = p - vec2(uintBitsToFloat(s.xAndLayer & ~31u), s.y);
    vec2 q = vec2(dot(d, axis), dot(d, vec2(-axis.y, axis.x)));
    sum += (1.0 - sum.a) * brushMask(float(s.xAndLayer & 31u), q, length(axis)) * unpackUnorm4x8(s.rgba);
    if (sum.a >= opaqueAlpha) break;
  }
  fragColor = sum;
}
