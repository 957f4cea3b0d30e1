#include "embed/cached_embedding.h"

#include <algorithm>

namespace overcoat {

CrossCheckResult crossCheckAndPolish(const FieldCache& cache, const StrokeEmbedder& embedder, const Camera& camera,
                                     EmbeddedStroke& stroke, int polishIterations) {
  CrossCheckResult out;
  const std::vector<double> errors = cache.crossCheck(stroke.pointsWorld);
  for (const double e : errors) out.maxErrorVoxels = std::max(out.maxErrorVoxels, e);
  if (out.maxErrorVoxels > cache.toleranceVoxels()) {
    out.polished = true;
    out.polish = embedder.polish(stroke, camera, cache.exact(), polishIterations);
  }
  return out;
}

}  // namespace overcoat
