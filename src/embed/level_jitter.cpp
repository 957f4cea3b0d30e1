#include "embed/level_jitter.h"

#include <random>

namespace overcoat {

const char* jitterPerName(JitterPer per) { return per == JitterPer::Stroke ? "stroke" : "point"; }

std::vector<double> levelOffsets(const LevelJitter& jitter, std::size_t pointCount) {
  std::vector<double> offsets(pointCount, 0.0);
  if (!(jitter.amount > 0.0) || pointCount == 0) return offsets;
  std::mt19937_64 rng(jitter.seed);
  // 53 random bits to a double in [0, 1), then to [-amount, amount].
  const auto draw = [&]() {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return jitter.amount * (2.0 * u - 1.0);
  };
  if (jitter.per == JitterPer::Stroke) {
    const double offset = draw();
    for (double& o : offsets) o = offset;
  } else {
    for (double& o : offsets) o = draw();
  }
  return offsets;
}

}  // namespace overcoat
