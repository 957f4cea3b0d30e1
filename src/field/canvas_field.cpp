#include "field/canvas_field.h"

#include "field/sphere_trace.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace overcoat {

void CanvasField::sampleBatch(const std::vector<Vec3>& pointsWorld, std::vector<FieldSample>& out) const {
  out.resize(pointsWorld.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pointsWorld.size(), 64),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      // Neighbouring points in a batch are usually close: one hint per chunk.
                      FieldQueryHint hint;
                      for (std::size_t i = range.begin(); i != range.end(); ++i)
                        out[i] = sample(pointsWorld[i], &hint);
                    });
}

SphereTraceResult CanvasField::traceLevel(const Vec3& o, const Vec3& d, double level, double tMin,
                                          const SphereTraceOptions& options) const {
  return sphereTrace(*this, o, d, level, tMin, options);
}

}  // namespace overcoat
