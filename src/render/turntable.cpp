#include "render/turntable.h"

#include <cstdio>

#include "util/error.h"

namespace overcoat {

Camera turntableCamera(const RenderScene& scene, const Camera& base, const TurntableSpec& spec, int frame) {
  if (spec.frames < 1) throw ArgumentError("turntable", "needs at least one frame");
  if (frame < 0 || frame >= spec.frames)
    throw ArgumentError("turntable", "frame " + std::to_string(frame) + " is outside 0.." + std::to_string(spec.frames - 1));
  const Eigen::Vector2d start = orbitAnglesOf(base, orbitCenter(scene, base));
  OrbitSpec orbit;
  orbit.azimuthDeg = start.x() + 360.0 * frame / spec.frames;
  orbit.elevationDeg = spec.elevationDeg ? *spec.elevationDeg : start.y();
  return orbitCamera(scene, base, orbit);
}

std::string turntableFrameName(int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", frame);
  return name;
}

}  // namespace overcoat
