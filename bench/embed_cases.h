#pragma once
// Stroke-embedding benchmark cases (issue 4, issue 8): ms per 100-point stroke on the
// ~100k-triangle torus, exact and on a warm cache, with 0 and 1,000 sculpt strokes:
//   embed.level_set, embed.hair, embed.feather.

#include "bench_result.h"

namespace overcoat::bench {

BenchResults embedLevelSetCase(const BenchOptions& options);
BenchResults embedHairCase(const BenchOptions& options);
BenchResults embedFeatherCase(const BenchOptions& options);

}  // namespace overcoat::bench
