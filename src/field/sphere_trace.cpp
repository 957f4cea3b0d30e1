#include "field/sphere_trace.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overcoat {

bool rayBoxInterval(const Vec3& o, const Vec3& d, const Aabb& box, double& tEnter, double& tExit) {
  tEnter = -std::numeric_limits<double>::infinity();
  tExit = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < box.lo[k] || o[k] > box.hi[k]) return false;
      continue;
    }
    double t0 = (box.lo[k] - o[k]) / d[k], t1 = (box.hi[k] - o[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    tEnter = std::max(tEnter, t0);
    tExit = std::min(tExit, t1);
  }
  return tEnter <= tExit;
}

bool traceInterval(const CanvasField& field, const Vec3& o, const Vec3& d, double level, double tMin,
                   const SphereTraceOptions& options, TraceInterval& out) {
  const Aabb fieldBox = field.bounds();
  const double scale = std::max(fieldBox.diagonal(), 1e-12);
  out.hitTolerance = options.hitTolerance >= 0.0 ? options.hitTolerance : 1e-7 * scale;
  // The level set lies within the field's box grown by max(level, 0): outside every sculpt
  // support f = f_P, and sculpt supports are inside the box.
  const Aabb levelBox = fieldBox.expanded(std::max(level, 0.0) + 1e-6 * scale);
  double boxEnter, boxExit;
  if (!rayBoxInterval(o, d, levelBox, boxEnter, boxExit) || boxExit < tMin) return false;
  out.tEnter = std::max(tMin, boxEnter);
  out.tExit = options.tMax >= 0.0 ? std::min(options.tMax, boxExit) : boxExit;
  return true;
}

SphereTraceResult sphereTrace(const CanvasField& field, const Vec3& o, const Vec3& d, double level, double tMin,
                              const SphereTraceOptions& options) {
  SphereTraceResult result;
  TraceInterval span;
  if (!traceInterval(field, o, d, level, tMin, options, span)) return result;
  const double tEnter = span.tEnter, tExit = span.tExit, tol = span.hitTolerance;

  FieldQueryHint hint;
  double t = tEnter;
  for (int step = 0; step < options.maxSteps; ++step) {
    result.steps = step + 1;
    const Vec3 p = o + t * d;
    const FieldSample s = field.sample(p, &hint);
    if (std::abs(s.value - level) <= tol) {
      result.status = SphereTraceStatus::Hit;
      result.t = t;
      result.sample = s;
      return result;
    }
    t += std::max(field.levelDistanceBound(p, level, s), 0.0);
    if (t > tExit) return result;  // Miss
  }
  result.status = SphereTraceStatus::StepLimit;
  return result;
}

}  // namespace overcoat
