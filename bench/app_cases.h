#pragma once
// app.dense_painting: overcoat-app as a user drives it, under Xvfb. The bumble bee demo
// (6,600 strokes, about 283k splats) is painted by the CLI, opened in the app at 1280x720,
// painted on with 20 strokes of 30 points in fresh places, then orbited for 60 frames. The
// app's --stats (frame_stats.h) gives the figures; `overcoat render` of the same painting
// at the same size is the opening's peer.

#include "bench_result.h"

namespace overcoat::bench {

BenchResults appDensePaintingCase(const BenchOptions& options);

}  // namespace overcoat::bench
