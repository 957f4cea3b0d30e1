#include "embed/embedded_stroke.h"

namespace overcoat {

void EmbeddedStroke::updatePoints(const Camera& camera) {
  const std::size_t n = tRay.size();
  pointsWorld.resize(n);
  widthWorld.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    pointsWorld[i] = problem.rays[i].at(tRay[i]);
    widthWorld[i] = widthPixels * pressure[i] * camera.worldPerPixel(pointsWorld[i]);
  }
}

}  // namespace overcoat
