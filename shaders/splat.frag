#version 330 core
// The brush mask scales all four premultiplied channels, so the output stays premultiplied
// and blending with (ONE, ONE_MINUS_SRC_ALPHA) is the over operator.

#include "brush_masks.glsl"

in vec2 qBrush;
flat in vec4 color;
flat in vec2 brush;  // x: layer; y: one pixel in brush units

out vec4 fragColor;

void main() {
  fragColor = color * brushMask(brush.x, qBrush, brush.y);
}
