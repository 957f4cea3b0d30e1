#pragma once
// What tracing a ray to a level set takes and gives, for every CanvasField's traceLevel.

#include "field/field_sample.h"

namespace overcoat {

struct SphereTraceOptions {
  int maxSteps = 1024;          // give up (status StepLimit) after this many steps
  double hitTolerance = -1.0;   // |f - l| that counts as a hit, field units; < 0: 1e-7 x field diagonal
  double tMax = -1.0;           // furthest ray depth, world units; < 0: where the ray leaves the field's box
};

enum class SphereTraceStatus { Hit, Miss, StepLimit };

struct SphereTraceResult {
  SphereTraceStatus status = SphereTraceStatus::Miss;
  double t = 0.0;      // ray depth of the hit, world units (valid when status == Hit)
  int steps = 0;
  FieldSample sample;  // field at the hit
  bool hit() const { return status == SphereTraceStatus::Hit; }
};

}  // namespace overcoat
