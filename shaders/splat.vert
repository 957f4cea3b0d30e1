#version 330 core
// One brush splat (paper 3.5): an instanced quad, four vertices of a triangle strip, placed
// in image pixels (origin top-left, y down) and rotated to the stroke's tangent.

layout(location = 0) in vec4 centerRadiusAngle;   // x, y (pixels), radius (pixels), angle (radians)
layout(location = 1) in vec4 colorPremultiplied;  // RGBA, premultiplied alpha
layout(location = 2) in uint brushLayer;          // BrushShape

uniform vec2 imageSizePixels;

out vec2 qBrush;           // brush coordinates: the unit disc is the brush
flat out vec4 color;       // everything but the position is constant over a splat
flat out vec2 brush;       // x: layer; y: one pixel in brush units

void main() {
  // Corners (0,0), (1,0), (0,1), (1,1) of the strip, from the vertex index alone.
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  vec2 local = corner * 2.0 - 1.0;
  // Half a pixel of margin: a pixel whose centre lies just outside the brush's edge is still
  // rasterised and gets its partial coverage from the mask, so even a brush that fills its
  // quad is anti-aliased.
  float radius = centerRadiusAngle.z;
  float padded = radius + 0.5;
  float c = cos(centerRadiusAngle.w), s = sin(centerRadiusAngle.w);
  vec2 pPixels = centerRadiusAngle.xy + padded * (local.x * vec2(c, s) + local.y * vec2(-s, c));
  gl_Position = vec4(2.0 * pPixels.x / imageSizePixels.x - 1.0, 1.0 - 2.0 * pPixels.y / imageSizePixels.y, 0.0, 1.0);
  qBrush = local * (padded / radius);
  color = colorPremultiplied;
  brush = vec2(float(brushLayer), 1.0 / radius);
}
