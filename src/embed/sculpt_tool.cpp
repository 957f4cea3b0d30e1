#include "embed/sculpt_tool.h"

#include <algorithm>
#include <cmath>

#include "field/sculpt_kernel.h"
#include "util/error.h"

namespace overcoat {

SculptStroke makeSculptStroke(const ProxyField& field, std::vector<Vec3> centerline, double height, double radius) {
  if (centerline.empty()) throw ArgumentError("sculpt", "the centerline has no points");
  if (!std::isfinite(radius) || radius <= 0.0)
    throw ArgumentError("sculpt", "the radius must be a positive number of world units");
  // A kernel of radius R vanishes at distance R: it cannot move the surface that far.
  if (!std::isfinite(height) || std::abs(height) >= radius)
    throw ArgumentError("sculpt", "the height must be finite and smaller than the radius");
  for (const Vec3& p : centerline)
    if (!p.allFinite()) throw ArgumentError("sculpt", "the centerline has a non-finite point");
  SculptStroke stroke;
  // The K that puts the surface at the height, as far as one kernel can without folding the
  // field: beyond kMaxSculptAmplitudePerRadius the bump stops rising (C(h, R) -> 0 as
  // h -> R would need an unbounded K: 36 h at 0.9 R).
  const double exact = field.amplitudeForHeight(centerline, height) / sculptKernel(std::abs(height), radius);
  const double limit = kMaxSculptAmplitudePerRadius * radius;
  stroke.amplitude = std::clamp(exact, -limit, limit);
  stroke.radius = radius;
  stroke.pointsWorld = std::move(centerline);
  return stroke;
}

}  // namespace overcoat
