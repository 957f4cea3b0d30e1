#pragma once
// Embedding-quality benchmark case (issue 8):
//   quality.silhouette  strokes that cross the silhouettes of the ~100k-triangle torus,
//                       embedded by our level set tool and by the naive surface placement
//                       (naive_surface_placement.h): fraction of input points placed on their
//                       level (a fallback or a dropped point is not), largest
//                       turn angle between consecutive segments, largest depth jump.

#include "bench_result.h"

namespace overcoat::bench {

BenchResults qualitySilhouetteCase(const BenchOptions& options);

}  // namespace overcoat::bench
