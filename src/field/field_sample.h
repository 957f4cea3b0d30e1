#pragma once
// A canvas field sample: value and gradient together, so the optimizer always sees a
// consistent pair (DESIGN.md §2).

#include "geometry/vec3.h"

namespace overcoat {

struct FieldSample {
  double value = 0.0;               // field value f(x), world units for an unsculpted SDF
  Vec3 gradient = Vec3::Zero();     // grad f(x), unitless (unit length for an SDF)
};

}  // namespace overcoat
