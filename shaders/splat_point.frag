#version 330 core
// The brush mask scales all four premultiplied channels (over operator, as splat.frag).

#include "brush_masks.glsl"

flat in vec4 color;
flat in vec4 brush;  // xy: scaled x axis of the brush on the image; z: layer; w: one pixel in brush units

out vec4 fragColor;

void main() {
  // gl_PointCoord runs right and down, as image coordinates do.
  vec2 l = gl_PointCoord * 2.0 - 1.0;
  vec2 q = vec2(dot(l, brush.xy), dot(l, vec2(-brush.y, brush.x)));
  fragColor = color * brushMask(brush.z, q, brush.w);
}
