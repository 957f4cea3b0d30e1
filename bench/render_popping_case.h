#pragma once
// render.popping: how much a splat order pops during camera motion. On the bundled demo
// paintings, pairs of turntable frames 1 degree apart: the share of painted pixels whose
// front-most stroke (front_stroke_map.h) changes from one frame to the next, for eq. 10
// as the paper has it and for the other orders, with each order's frame time in the same run.

#include "bench_result.h"

namespace overcoat::bench {

BenchResults renderPoppingCase(const BenchOptions& options);

}  // namespace overcoat::bench
