#pragma once
// Turntables: N frames evenly around the painting, starting at the painting camera's
// azimuth (frame 0 looks from where the artist painted) and turning counter-clockwise seen
// from above, at a fixed elevation. Frame names depend only on the frame index, so any
// slice rendered on any machine drops into the same folder.

#include <optional>
#include <string>

#include "render/orbit_camera.h"

namespace overcoat {

struct TurntableSpec {
  int frames = 72;                          // frames in a full turn, >= 1
  std::optional<double> elevationDeg;       // empty: the painting camera's elevation
};

// The camera of frame `frame` (0-based, < spec.frames) of the turn around `base`.
// Throws ArgumentError for a frame outside [0, frames) or a bad elevation.
Camera turntableCamera(const RenderScene& scene, const Camera& base, const TurntableSpec& spec, int frame);

// "frame_0000.png": the 4-digit, zero-based frame index (more digits past 9999).
std::string turntableFrameName(int frame);

}  // namespace overcoat
