#pragma once
// Random level offsets for fuzzy strokes (paper 3.3.3: "the target level can be displaced by
// a random amount for each stroke, or even for each individual stroke point").
//
// Reproducible: offsets come from std::mt19937_64 (whose output sequence the C++ standard
// fixes) seeded with the script's seed, mapped to [-amount, amount] by our own arithmetic,
// not by std::uniform_real_distribution (whose algorithm differs between libraries).

#include <cstdint>
#include <vector>

namespace overcoat {

enum class JitterPer { Stroke, Point };

// "stroke" / "point".
const char* jitterPerName(JitterPer per);

struct LevelJitter {
  double amount = 0.0;  // largest |offset|, field units (>= 0); 0 disables jitter
  JitterPer per = JitterPer::Stroke;
  std::uint64_t seed = 1;
};

// One offset per input point, uniform in [-amount, amount]: all equal for JitterPer::Stroke,
// independent for JitterPer::Point. Same jitter and count, same offsets. All zero when
// amount is 0.
std::vector<double> levelOffsets(const LevelJitter& jitter, std::size_t pointCount);

}  // namespace overcoat
