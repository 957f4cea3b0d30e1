#pragma once
// Embedding on the sparse cache (DESIGN.md §3): the cache answers the optimiser's queries,
// then every stroke is checked at its final points against the exact field, and a stroke
// whose error exceeds the cache's tolerance is polished on the exact field.

#include "cache/field_cache.h"
#include "embed/stroke_embedder.h"

namespace overcoat {

struct CrossCheckResult {
  double maxErrorVoxels = 0.0;   // largest |cached - exact| at the stroke's points, voxels
  bool polished = false;         // the error exceeded the cache's tolerance
  DepthOptimizerResult polish;   // the exact-field re-optimisation, when polished
};

// Cross-checks `stroke` (embedded by `embedder` on `cache`) at every point; when the
// largest error exceeds cache.toleranceVoxels(), re-optimises it from its current depths
// on cache.exact() for at most polishIterations L-BFGS iterations. Never throws.
CrossCheckResult crossCheckAndPolish(const FieldCache& cache, const StrokeEmbedder& embedder, const Camera& camera,
                                     EmbeddedStroke& stroke, int polishIterations = 30);

}  // namespace overcoat
