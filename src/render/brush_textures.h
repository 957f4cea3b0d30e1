#pragma once
// The brush tips splats are stamped with: coverage masks defined by closed-form functions
// of the brush coordinates (u along the stroke, v across it, both -1..1; the unit disc is
// the brush's diameter). The same functions are evaluated on the CPU into the texture
// layers here (one texel = the anti-aliasing width) and in shaders/brush_masks.glsl per
// pixel (one pixel = the anti-aliasing width), so textured and analytic drawing agree.
// Deterministic: the bristle brush's streaks come from a seed through a fixed generator.

#include <array>
#include <cstdint>
#include <vector>

#include "render/brush_shape.h"

namespace overcoat {

// One periodic (triangle-wave) streak pattern across the bristle brush.
struct BristleWave {
  double frequency = 0.0;  // radians per unit of v
  double phase = 0.0;      // radians
  double amplitude = 0.0;  // coverage
};

// The bristle brush's three streak waves for `seed` (the same on every machine).
std::array<BristleWave, 3> bristleWaves(std::uint32_t seed);

// Coverage 0..1 of `shape` at brush coordinates (u, v). aaWidth: the width of the
// anti-aliasing ramp at the rim, in brush units (2 / texels, or 1 / radius in pixels);
// streaks finer than two of it fade out (no aliasing).
//   round_soft: full in the middle, a smooth fall-off over the outer 70% of the radius;
//   round_hard: a disc;
//   flat:       a chisel tip, 0.6 of the diameter along the stroke, full width across;
//   bristle:    streaks along the stroke in a round envelope that thins towards the rim;
//   square:     the whole square.
double brushCoverage(BrushShape shape, double u, double v, double aaWidth, const std::array<BristleWave, 3>& waves);

// The brush texture array's side, texels: the procedural masks and the tip images alike.
inline constexpr int kBrushTipTexturePixels = 128;

struct BrushTexture {
  int sizePixels = 0;                  // square, sizePixels x sizePixels texels
  std::vector<std::uint8_t> coverage;  // row-major, row 0 at v = -1; 0..255

  // Coverage at texel (i, j) as 0..1.
  double at(int i, int j) const { return coverage[static_cast<std::size_t>(j) * sizePixels + i] / 255.0; }
};

// The mask of one shape sampled at texel centres, sizePixels texels square (>= 8).
// Throws ArgumentError for a smaller size.
BrushTexture makeBrushTexture(BrushShape shape, int sizePixels, std::uint32_t seed = kDefaultBrushSeed);

// Every shape in BrushShape order, one layer each for the texture array.
std::vector<BrushTexture> makeBrushTextures(int sizePixels, std::uint32_t seed = kDefaultBrushSeed);

}  // namespace overcoat
