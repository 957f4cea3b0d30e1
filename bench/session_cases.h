#pragma once
// session.heavy_sculpt: whole painting sessions (heavy_sculpt_session.h) replayed on the exact
// field and on the cache in the same run.

#include "bench_result.h"

namespace overcoat::bench {

BenchResults sessionHeavySculptCase(const BenchOptions& options);

}  // namespace overcoat::bench
