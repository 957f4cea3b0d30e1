#pragma once
// Splat-renderer benchmark cases (issue 6, issue 8), headless (OSMesa's llvmpipe here, EGL
// where a GPU exists):
//   render.table1         synthetic paintings with the splat counts of the paper's Table 1 at
//                         1280x720: ms split into generate, sort and draw, against the
//                         paper's times (quoted constants: GPU, 2011); and one line per
//                         bundled demo painting (render.table1.demo_*, no peer, not summed),
//                         each with its splat diameter, spacing and layers;
//   render.fill_baseline  the image tiled with 200-pixel splats, layer over layer, through
//                         the same program, primitive (within llvmpipe's point size) and
//                         blending, scaled to the splats' fragment count, same run.
// Both come from one measurement (draw and fill interleaved per repetition).

#include "bench_result.h"

namespace overcoat::bench {

// Results named render.table1[.SCENE[...]] and render.fill_baseline[.SCENE]. Prints the
// per-configuration draw table and the sort comparison to stdout. Throws GlError when no
// headless OpenGL 3.3 context can be made.
BenchResults renderCases(const BenchOptions& options);

}  // namespace overcoat::bench
