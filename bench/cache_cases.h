#pragma once
// Sparse-cache benchmark cases (issue 3, issue 8):
//   cache.sample          warm cached sample against the exact field on the ~100k-triangle
//                         torus, with the p99 error (voxels) and sign flips;
//   cache.lazy_vs_eager   a recorded painting session (data/demos/tree/input.json) replayed
//                         on lazy caches: bytes and time to the first stroke against OpenVDB's
//                         meshToSignedDistanceField over the same bands;
//   cache.sculpt_update   one sculpt stroke of R = 16 voxels brought into a filled cache
//                         under 1,000 overlapping sculpts (and its undo).

#include "bench_result.h"

namespace overcoat::bench {

BenchResults cacheSampleCase(const BenchOptions& options);
BenchResults cacheLazyVsEagerCase(const BenchOptions& options);
BenchResults cacheSculptUpdateCase(const BenchOptions& options);

}  // namespace overcoat::bench
