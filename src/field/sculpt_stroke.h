#pragma once
// A sculpt stroke (paper 3.4): a 3D polyline whose kernel is subtracted from the field.

#include <vector>

#include "geometry/aabb.h"
#include "geometry/vec3.h"

namespace overcoat {

struct SculptStroke {
  std::vector<Vec3> pointsWorld;  // polyline centerline, world units; one point is a dab
  double radius = 0.0;            // R, world units, > 0
  double amplitude = 0.0;         // K, field units; positive raises the surface outward

  // Everything within `radius` of the polyline: the kernel's support.
  Aabb supportBounds() const {
    Aabb b;
    for (const Vec3& p : pointsWorld) b.extend(p);
    return b.expanded(radius);
  }
};

}  // namespace overcoat
