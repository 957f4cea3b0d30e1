#pragma once
// A named 1280x720 camera of 40 degrees looking at the origin from `distance` world units, at
// an azimuth about +Y (0 on +Z) and an elevation, radians: the generated sessions' views.

#include <cmath>
#include <string>

#include "paint/input_script.h"

namespace overcoat::bench {

inline ScriptCamera orbitScriptCamera(std::string name, double azimuth, double elevation, double distance) {
  ScriptCamera c;
  c.name = std::move(name);
  c.camera.eye = distance * Vec3(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                                 std::cos(elevation) * std::cos(azimuth));
  c.camera.target = Vec3::Zero();
  c.camera.fovYDeg = 40.0;
  c.camera.widthPixels = 1280;
  c.camera.heightPixels = 720;
  return c;
}

}  // namespace overcoat::bench
