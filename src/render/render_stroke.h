#pragma once
// A paint stroke as the renderer needs it (paper 3.2): the embedded 3D centerline with,
// per point, the view ray it was embedded along, its width and its pressure; one colour
// and brush per stroke; the sequence number that orders strokes on one surface (eq. 10).
// Built from a painting document (render_scene.h) or by the app from its live strokes.

#include <Eigen/Core>
#include <vector>

#include "geometry/vec3.h"
#include "geometry/vec4.h"
#include "render/brush_shape.h"

namespace overcoat {


// How a stroke is stamped, as a brush setting.
struct BrushSettings {
  BrushShape shape = BrushShape::RoundSoft;
  int tip = -1;  // a brush tip image (RenderScene::brushTips) drawn instead of the shape; -1: none
  // How much pressure scales the width (0: not at all, 1: width * pressure). 0 by default,
  // because the embedder already stores width = width_px * pressure * world size of a pixel.
  double pressureToWidth = 0.0;
  // How much pressure scales the opacity (0: not at all, 1: opacity * pressure).
  double pressureToOpacity = 0.0;
  // Splat spacing along the stroke as a fraction of the local projected diameter.
  double spacing = 0.15;
};

struct RenderStroke {
  int seq = 0;                        // paint order; later strokes have larger numbers
  std::vector<Vec3> pointsWorld;      // centerline, world units
  std::vector<Vec3> raysWorld;        // unit view direction each point was embedded along
  std::vector<double> widthWorld;     // diameter at each point, world units
  std::vector<double> pressure;       // pen pressure at each point, 0..1
  Vec4 color = Vec4(0.0, 0.0, 0.0, 1.0);   // straight (not premultiplied) RGBA, 0..1
  std::vector<Vec4> pointColors;      // optional per-point straight RGBA; empty: `color`
  double opacity = 1.0;               // 0..1, times the colour's alpha; see splat_generator.h
  BrushSettings brush;

  std::size_t size() const { return pointsWorld.size(); }
  // The colour at point i (per-point colour if given, else the stroke's).
  const Vec4& colorAt(std::size_t i) const { return pointColors.empty() ? color : pointColors[i]; }
};

}  // namespace overcoat
