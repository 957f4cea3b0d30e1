#pragma once
// Sphere tracing (Hart 1994) along a ray to the frontmost crossing of level l, with the
// step bound of paper eq. 9 supplied by the field.

#include "field/canvas_field.h"

namespace overcoat {

// Traces origin + t * direction (direction unit length, world units) from t = tMin to the
// first point where f = level. Never steps past a crossing: every step is a lower bound on
// the distance to the level set.
SphereTraceResult sphereTrace(const CanvasField& field, const Vec3& originWorld, const Vec3& directionUnit,
                              double level, double tMin = 0.0, const SphereTraceOptions& options = {});

// Where a ray can meet `level` of `field`: depths [tEnter, tExit] (world units) inside the
// field's box grown by max(level, 0), clipped below at tMin and above at options.tMax, and
// the |f - level| that counts as a hit. False when the ray cannot meet the level.
struct TraceInterval {
  double tEnter = 0.0, tExit = 0.0, hitTolerance = 0.0;
};
bool traceInterval(const CanvasField& field, const Vec3& originWorld, const Vec3& directionUnit, double level,
                   double tMin, const SphereTraceOptions& options, TraceInterval& out);

// The [tEnter, tExit] interval where the ray is inside box; false if it misses.
bool rayBoxInterval(const Vec3& origin, const Vec3& direction, const Aabb& box, double& tEnter, double& tExit);

}  // namespace overcoat
