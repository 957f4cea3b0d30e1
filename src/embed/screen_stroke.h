#pragma once
// A stroke as the artist painted it: 2D points on the image of one camera, with pressure.

#include <vector>

#include "geometry/camera.h"

namespace overcoat {

struct ScreenStroke {
  std::vector<Vec2> sPixels;      // image points, pixels, origin top-left, y down (camera.h)
  std::vector<double> pressure;   // one per point, 0..1
  double widthPixels = 1.0;       // brush width at full pressure, pixels
};

}  // namespace overcoat
