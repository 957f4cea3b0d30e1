#pragma once
// Paint strokes as meshes, for tools outside the program (glTF export): each stroke a
// ribbon along its centre line, as wide as the renderer draws it (RenderStroke::widthWorld)
// and lying on the canvas: across the stroke runs the field gradient crossed with the
// stroke's tangent, so the ribbon's normal is the gradient's part normal to the stroke.
// Where the stroke runs along the gradient (hair and feathers growing out) or no gradient
// is known, across is the painting ray crossed with the tangent: the ribbon faces the view
// it was painted from.

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/vec3.h"
#include "geometry/vec4.h"
#include "render/render_stroke.h"

namespace overcoat {

struct RibbonMesh {
  std::vector<Vec3> positionsWorld;  // per centre-line point: its left, then its right edge
  std::vector<Vec3> normalsWorld;    // unit
  std::vector<Vec4> colors;          // straight RGBA 0..1: the stroke's colour, alpha its opacity with pressure
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from the normal's side
};

// Appends the ribbon of `stroke` to `mesh`. gradientsWorld: the canvas gradient at each
// point (empty or zero where unknown). A one-point stroke (a dab) becomes a square as wide
// as the stroke. Nothing for a stroke without points.
void appendStrokeRibbon(const RenderStroke& stroke, const std::vector<Vec3>& gradientsWorld, RibbonMesh& mesh);

}  // namespace overcoat
