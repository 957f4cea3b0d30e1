#pragma once
// How a paint stroke is drawn: colour, width at paint time, splat shape (paper 3.2, 3.5).

#include <array>
#include <string>

namespace overcoat {

struct Brush {
  std::array<double, 4> color = {0.0, 0.0, 0.0, 1.0};  // r, g, b, a in 0..1 (a is the opacity)
  double widthPixels = 8.0;                             // at full pressure, in the painting view
  std::string shape = "round";                          // one of brushShapes()
  // How much pen pressure scales the width and the opacity, each in 0..1: 0 pressure has no
  // effect, 1 fully proportional (width_px * pressure, alpha * pressure), in between linear:
  // scale = 1 + k * (pressure - 1). The defaults are what every brush did before these were
  // settings: the embedder stores width = width_px * pressure * world size of a pixel, and
  // the opacity ignored pressure.
  double pressureToWidth = 1.0;
  double pressureToOpacity = 0.0;
  // A brush tip image (render/brush_tip_image.h): its absolute path; when set it replaces
  // `shape`. Files write it relative to their own folder; bundled tips are in
  // data/brushes/. Empty: the procedural shape.
  std::string tip{};

  bool operator==(const Brush&) const = default;
};

// The splat shapes a brush may name, as the renderer draws them (src/render/brush_shape.h):
// "round" (hard edge), "soft" (soft edge), "flat", "bristle", "square", and the renderer's
// own spellings "round_hard", "round_soft".
inline constexpr std::array<const char*, 7> brushShapes() {
  return {"round", "soft", "flat", "bristle", "square", "round_hard", "round_soft"};
}

}  // namespace overcoat
