#include "embed/cached_embedding.h"

#include <algorithm>

#include "embed/patched_cache_field.h"

namespace overcoat {

CrossCheckResult crossCheckAndPolish(const FieldCache& cache, const StrokeEmbedder& embedder, const Camera& camera,
                                     EmbeddedStroke& stroke, int polishIterations, double patchRadiusVoxels) {
  CrossCheckResult out;
  const double tolerance = cache.toleranceVoxels();
  const std::vector<double> errors = cache.crossCheck(stroke.pointsWorld);
  std::vector<Vec3> over;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    out.maxErrorVoxels = std::max(out.maxErrorVoxels, errors[i]);
    if (errors[i] > tolerance) over.push_back(stroke.pointsWorld[i]);
  }
  if (over.empty()) return out;
  out.polished = true;

  // First on the exact field near the points over tolerance only. It holds when every other
  // point still meets the tolerance where it ended; else the whole stroke goes exact.
  const PatchedCacheField patched(cache, over, patchRadiusVoxels * cache.voxelSize());
  out.polish = embedder.polish(stroke, camera, patched, polishIterations);
  std::vector<Vec3> outside;
  for (const Vec3& p : stroke.pointsWorld)
    if (!patched.patched(p)) outside.push_back(p);
  const std::vector<double> after = cache.crossCheck(outside);
  const bool holds = std::all_of(after.begin(), after.end(), [&](double e) { return e <= tolerance; });
  out.exactPoints = stroke.pointsWorld.size() - outside.size();
  if (!holds) {
    const DepthOptimizerResult first = out.polish;
    out.polish = embedder.polish(stroke, camera, cache.exact(), polishIterations);
    out.polish.iterations += first.iterations;
    out.polish.evaluations += first.evaluations;
    out.exactPoints = stroke.pointsWorld.size();
  }
  return out;
}

}  // namespace overcoat
