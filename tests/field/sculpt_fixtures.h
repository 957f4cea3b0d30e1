#pragma once
// Random sculpt strokes on the unit sphere, inward and outward, for the field tests.

#include <random>
#include <vector>

#include "field/sculpt_stroke.h"

namespace overcoat::test {

// `count` short polylines lying near the unit sphere's surface, radii 0.08..0.3, amplitudes
// of both signs up to `maxAmplitude`.
inline std::vector<SculptStroke> randomSculpts(std::size_t count, std::uint64_t seed, double maxAmplitude = 0.15) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<SculptStroke> strokes;
  for (std::size_t i = 0; i < count; ++i) {
    SculptStroke s;
    Vec3 p = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Vec3 dir = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const int points = 1 + static_cast<int>(rng() % 6);
    for (int k = 0; k < points; ++k) {
      s.pointsWorld.push_back(p * (1.0 + 0.05 * (u(rng) - 0.5)));
      p = (p + 0.06 * dir).normalized();
    }
    s.radius = 0.08 + 0.22 * u(rng);
    s.amplitude = maxAmplitude * (2.0 * u(rng) - 1.0);
    strokes.push_back(std::move(s));
  }
  return strokes;
}

}  // namespace overcoat::test
