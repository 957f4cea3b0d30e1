#pragma once
// How far a stroke moved when it was embedded again (a sculpt carried it, its proxy was
// moved or replaced): the distance of each old point to where it went.

#include <cstddef>
#include <vector>

#include "paint/painting.h"

namespace overcoat {

struct StrokeDisplacement {
  double maxWorld = 0.0;     // world units
  double medianWorld = 0.0;
  double meanWorld = 0.0;
  bool resplit = false;      // the pieces or their points no longer correspond one to one:
                             // each old point was compared with the nearest new one
};

// Per old piece when the stroke kept its number of pieces (points compared by index, along
// the shorter list when a piece's refinement changed its length); else one entry for the
// whole stroke, each old point against the nearest new point. Empty for a stroke without
// pieces.
std::vector<StrokeDisplacement> pieceDisplacements(const std::vector<PaintingStroke>& before,
                                                   const std::vector<PaintingStroke>& after);

// The whole stroke: every old point's move, as above, in one summary.
StrokeDisplacement strokeDisplacement(const std::vector<PaintingStroke>& before, const std::vector<PaintingStroke>& after);

}  // namespace overcoat
