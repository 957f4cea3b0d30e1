#pragma once
// Sculpting moves the strokes already painted (paper §1: artists sculpt "to shape the
// canvas before painting into it, or move strokes that have already been embedded").
// After a sculpt is added to the field, every earlier stroke it reaches is embedded again
// from its own 2D input, camera, tool and levels, on the sculpted field. Pinned strokes
// stay where they are.

#include <cstddef>
#include <vector>

#include "paint/document_canvas.h"
#include "paint/stroke_displacement.h"
#include "util/interrupter.h"

namespace overcoat {

// The stroke actions before `sculptAction` (a sculpt of `state`) that it reaches: on its
// proxy, not pinned, with a point, or the view ray in front of it, closer to one of its
// kernels' centerlines than the kernel's radius plus half the stroke's width there (the
// field changes only there, and embedding reads the field along the rays), the radius
// grown by `marginWorld` (carryMarginWorld). Ascending.
std::vector<std::size_t> strokesReachedBySculpt(const DocumentState& state, std::size_t sculptAction,
                                                double marginWorld = 0.0);

// How far beyond R a sculpt changes the field `canvas` paints `proxy` on: a cache's
// interpolant reads corners up to a voxel diagonal away; the exact field, nothing.
double carryMarginWorld(const DocumentCanvas& canvas, const std::string& proxy);

struct CarriedStroke {
  std::size_t action = 0;
  DocumentAction embedded;            // the input unchanged, the pieces on the sculpted field
  std::vector<StrokeReport> reports;  // one per new piece, as embedAction gives them
  StrokeDisplacement moved;           // how far its points went
};

// Embeds those strokes again on `canvas`, which must already hold the sculpt, in parallel.
// Only reads the canvas and the state (it may run on a worker, as embedAction). Throws
// ArgumentError naming the first stroke action that is not a stroke or cannot be embedded,
// and InterruptedError when `interrupter` (may be null; asked from one thread at a time,
// before and after each stroke) says stop: the strokes under way finish, no more start.
std::vector<CarriedStroke> carryStrokes(const DocumentCanvas& canvas, const DocumentState& state,
                                        const std::vector<std::size_t>& strokeActions, Interrupter* interrupter = nullptr);

}  // namespace overcoat
