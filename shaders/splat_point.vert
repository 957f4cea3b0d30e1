#version 330 core
// One brush splat as a point sprite: the same splat as splat.vert's instanced quad, drawn
// as one vertex. Software rasterisers (llvmpipe) set up a point several times faster than
// the two triangles of a quad (docs/rendering.md). The brush is rotated in the fragment
// shader, so the point's square must hold the rotated brush.

layout(location = 0) in vec4 centerRadiusAngle;   // x, y (pixels), radius (pixels), angle (radians)
layout(location = 1) in vec4 colorPremultiplied;  // RGBA, premultiplied alpha
layout(location = 2) in uint brushLayer;          // BrushShape

// The viewport is the image grown by a margin on every side (points are culled by their
// centre), given as (x0, y0, width, height) in image pixels.
uniform vec4 viewportPixels;
uniform int squareLayer;   // the square and the tip images after it reach beyond the unit disc

// Two flat vec4s: llvmpipe sets up every varying of every point, so fewer is faster (the
// same five values in five varyings measured 10-15% slower on 450k small splats).
flat out vec4 color;
flat out vec4 brush;       // xy: the brush's x axis times the point-to-brush scale; z: layer; w: one pixel in brush units

void main() {
  vec2 p = centerRadiusAngle.xy;
  gl_Position = vec4(2.0 * (p.x - viewportPixels.x) / viewportPixels.z - 1.0,
                     1.0 - 2.0 * (p.y - viewportPixels.y) / viewportPixels.w, 0.0, 1.0);
  float c = cos(centerRadiusAngle.w), s = sin(centerRadiusAngle.w);
  float radius = centerRadiusAngle.z;
  // A rotated square (or tip image) reaches |cos| + |sin| of its radius; the shapes before
  // it lie in its disc.
  float reach = int(brushLayer) >= squareLayer ? abs(c) + abs(s) : 1.0;
  float halfSize = radius * reach + 0.5;  // + half a pixel so the rim is anti-aliased (see splat.vert)
  gl_PointSize = 2.0 * halfSize;
  color = colorPremultiplied;
  brush = vec4(vec2(c, s) * (halfSize / radius), float(brushLayer), 1.0 / radius);
}
