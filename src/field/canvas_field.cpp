#include "field/canvas_field.h"

#include "field/sample_in_parallel.h"
#include "field/sphere_trace.h"

namespace overcoat {

void CanvasField::sampleBatch(const std::vector<Vec3>& pointsWorld, std::vector<FieldSample>& out) const {
  out.resize(pointsWorld.size());
  sampleInParallel(
      *this, pointsWorld.size(), [&](std::size_t i) -> const Vec3& { return pointsWorld[i]; },
      [&](std::size_t i, const FieldSample& s) { out[i] = s; });
}

SphereTraceResult CanvasField::traceLevel(const Vec3& o, const Vec3& d, double level, double tMin,
                                          const SphereTraceOptions& options) const {
  return sphereTrace(*this, o, d, level, tMin, options);
}

}  // namespace overcoat
