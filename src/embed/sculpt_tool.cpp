#include "embed/sculpt_tool.h"

#include <cmath>

#include "field/sculpt_kernel.h"
#include "util/error.h"

namespace overcoat {

SculptStroke makeSculptStroke(const ProxyField& field, std::vector<Vec3> centerline, double height, double radius) {
  if (centerline.empty()) throw ArgumentError("sculpt", "the centerline has no points");
  if (!std::isfinite(radius) || radius <= 0.0)
    throw ArgumentError("sculpt", "the radius must be a positive number of world units");
  // A kernel of radius R vanishes at distance R: it cannot move the surface that far.
  if (!std::isfinite(height) || std::abs(height) >= 0.95 * radius)
    throw ArgumentError("sculpt", "the height must be finite and smaller than 0.95 x the radius");
  for (const Vec3& p : centerline)
    if (!p.allFinite()) throw ArgumentError("sculpt", "the centerline has a non-finite point");
  SculptStroke stroke;
  stroke.amplitude = field.amplitudeForHeight(centerline, height) / sculptKernel(std::abs(height), radius);
  stroke.radius = radius;
  stroke.pointsWorld = std::move(centerline);
  return stroke;
}

}  // namespace overcoat
