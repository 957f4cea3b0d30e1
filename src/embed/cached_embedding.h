#pragma once
// Embedding on the sparse cache (DESIGN.md §3): the cache answers the optimiser's queries,
// then every stroke is checked at its final points against the exact field, and a stroke
// whose error exceeds the cache's tolerance is polished on the exact field: first near the
// points over the tolerance only (PatchedCacheField), and wholly when any other point ends
// over it.

#include "cache/field_cache.h"
#include "embed/stroke_embedder.h"

namespace overcoat {

struct CrossCheckResult {
  double maxErrorVoxels = 0.0;   // largest |cached - exact| at the stroke's points, voxels
  bool polished = false;         // the error exceeded the cache's tolerance
  DepthOptimizerResult polish;   // the exact-field re-optimisation, when polished (both
                                 // rounds' iterations and evaluations when it went whole)
  std::size_t exactPoints = 0;   // points the polish ended on the exact field (all: whole)
};

// A point moves a fraction of a voxel in a polish (the cache's error over the field's
// slope); a patch of this radius around it keeps it on the exact field throughout.
constexpr double kPolishPatchRadiusVoxels = 1.5;

// Cross-checks `stroke` (embedded by `embedder` on `cache`) at every point; when the
// largest error exceeds cache.toleranceVoxels(), re-optimises it from its current depths
// for at most polishIterations L-BFGS iterations on the exact field near the points over
// it and the cache elsewhere; if a point answered by the cache then ends over the
// tolerance, again on cache.exact() alone. Never throws.
CrossCheckResult crossCheckAndPolish(const FieldCache& cache, const StrokeEmbedder& embedder, const Camera& camera,
                                     EmbeddedStroke& stroke, int polishIterations = 30,
                                     double patchRadiusVoxels = kPolishPatchRadiusVoxels);

}  // namespace overcoat
