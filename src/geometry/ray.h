#pragma once
// A view ray: the embedding's only degree of freedom per stroke point is its depth along
// one (paper 3.3: p_i = o_i + t_i d_i), so the point always projects back where it was painted.

#include "geometry/vec3.h"

namespace overcoat {

struct Ray {
  Vec3 origin = Vec3::Zero();       // world units (the eye, or the pixel's spot on the ortho eye plane)
  Vec3 direction = Vec3::UnitZ();   // unit length

  // The point at depth tRay (world units along the unit direction).
  Vec3 at(double tRay) const { return origin + tRay * direction; }
};

}  // namespace overcoat
