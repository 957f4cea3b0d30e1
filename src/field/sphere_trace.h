#pragma once
// Sphere tracing (Hart 1994) along a ray to the frontmost crossing of level l, with the
// step bound of paper eq. 9 supplied by the field.

#include "field/canvas_field.h"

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

// Traces origin + t * direction (direction unit length, world units) from t = tMin to the
// first point where f = level. Never steps past a crossing: every step is a lower bound on
// the distance to the level set.
SphereTraceResult sphereTrace(const CanvasField& field, const Vec3& originWorld, const Vec3& directionUnit,
                              double level, double tMin = 0.0, const SphereTraceOptions& options = {});

// The [tEnter, tExit] interval where the ray is inside box; false if it misses.
bool rayBoxInterval(const Vec3& origin, const Vec3& direction, const Aabb& box, double& tEnter, double& tExit);

}  // namespace overcoat
