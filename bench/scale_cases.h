#pragma once
// scale.million_strokes: a generated painting of a million strokes (scale_painting.h), saved,
// loaded, counted and rendered at 720p, with peak memory, at the full size and a tenth of it
// so that growth can be judged.

#include "bench_result.h"

namespace overcoat::bench {

BenchResults scaleMillionStrokesCase(const BenchOptions& options);

}  // namespace overcoat::bench
