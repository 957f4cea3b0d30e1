#include "render/brush_textures.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "util/error.h"

namespace overcoat {
namespace {

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// A 32-bit xorshift generator: its sequence is fixed by its definition, unlike
// std::uniform_real_distribution's, so brushes are identical everywhere.
class Xorshift32 {
 public:
  explicit Xorshift32(std::uint32_t seed) : state_(seed ? seed : 0x9E3779B9u) {}
  double uniform() {  // [0, 1)
    state_ ^= state_ << 13;
    state_ ^= state_ >> 17;
    state_ ^= state_ << 5;
    return (state_ >> 8) * (1.0 / 16777216.0);
  }

 private:
  std::uint32_t state_;
};

}  // namespace

std::array<BristleWave, 3> bristleWaves(std::uint32_t seed) {
  Xorshift32 rng(seed);
  std::array<BristleWave, 3> waves;
  // Three bands of streak widths, so the pattern does not repeat visibly across the brush.
  const double lo[3] = {18.0, 31.0, 47.0}, hi[3] = {26.0, 42.0, 63.0};
  for (int k = 0; k < 3; ++k) {
    waves[k].frequency = lo[k] + (hi[k] - lo[k]) * rng.uniform();
    waves[k].phase = 2.0 * std::numbers::pi * rng.uniform();
    waves[k].amplitude = 0.22 + 0.12 * rng.uniform();
  }
  return waves;
}

double brushCoverage(BrushShape shape, double u, double v, double aa, const std::array<BristleWave, 3>& waves) {
  const double r = std::sqrt(u * u + v * v);
  // Every formula here is mirrored in shaders/brush_masks.glsl.
  switch (shape) {
    case BrushShape::RoundSoft: return 1.0 - smoothstep(0.3, 1.0, r);
    case BrushShape::RoundHard: return std::clamp((1.0 - r) / aa + 0.5, 0.0, 1.0);
    case BrushShape::Flat: {
      // Rounded rectangle: half-extent 0.3 along the stroke, 0.94 across, corner radius 0.06.
      const double du = std::max(std::abs(u) - 0.24, 0.0), dv = std::max(std::abs(v) - 0.88, 0.0);
      return std::clamp(0.5 - (std::sqrt(du * du + dv * dv) - 0.06) / aa, 0.0, 1.0);
    }
    case BrushShape::Bristle: {
      double streak = 0.5;
      for (const BristleWave& w : waves) {
        // A wave whose period is under two anti-aliasing widths cannot be shown: fade it.
        const double period = 2.0 * std::numbers::pi / (w.frequency * aa);
        // A triangle wave (cheaper than sin in a software rasteriser's shader, as streaky).
        const double turns = (w.frequency * v + w.phase) / (2.0 * std::numbers::pi) + 0.25;
        const double wave = 1.0 - 4.0 * std::abs(turns - std::floor(turns) - 0.5);
        streak += w.amplitude * std::clamp(0.5 * (period - 2.0), 0.0, 1.0) * wave;
      }
      return std::clamp(streak, 0.0, 1.0) * (1.0 - smoothstep(0.55, 1.0, r));
    }
    case BrushShape::Square: return std::clamp((1.0 - std::max(std::abs(u), std::abs(v))) / aa + 0.5, 0.0, 1.0);
  }
  return 0.0;
}

BrushTexture makeBrushTexture(BrushShape shape, int size, std::uint32_t seed) {
  if (size < 8) throw ArgumentError("makeBrushTexture", "brush textures need at least 8 texels a side");
  BrushTexture t;
  t.sizePixels = size;
  t.coverage.resize(static_cast<std::size_t>(size) * size);
  const double texel = 2.0 / size;  // one texel in the -1..1 square
  const std::array<BristleWave, 3> waves = bristleWaves(seed);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const double c = brushCoverage(shape, (i + 0.5) * texel - 1.0, (j + 0.5) * texel - 1.0, texel, waves);
      t.coverage[static_cast<std::size_t>(j) * size + i] = static_cast<std::uint8_t>(std::lround(255.0 * c));
    }
  return t;
}

std::vector<BrushTexture> makeBrushTextures(int size, std::uint32_t seed) {
  std::vector<BrushTexture> all;
  for (int s = 0; s < kBrushShapeCount; ++s) all.push_back(makeBrushTexture(static_cast<BrushShape>(s), size, seed));
  return all;
}

}  // namespace overcoat
