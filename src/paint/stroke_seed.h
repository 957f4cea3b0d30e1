#pragma once
// The jitter seed of a stroke that names none (paper 3.3.3: fuzzy strokes displace their
// level at random). Derived from the painting's seed and the stroke's own identity, its
// view, proxy, tool, levels and input points, so every stroke gets its own offsets, the
// same on every replay and on every machine, and no delete, undo or reorder elsewhere in
// the painting changes them. Strokes with identical input are told apart by occurrence:
// 0 for the first such stroke in paint order, 1 for the next, and so on.

#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "paint/input_script.h"

namespace overcoat {

// The seed a painting without a "seed" key has.
inline constexpr std::uint64_t kDefaultPaintingSeed = 1;

// A 64-bit hash of what the stroke is: equal for strokes with identical input.
std::uint64_t strokeIdentity(const ScriptAction& stroke);

// The stroke's jitter seed, from the painting's seed, its identity and its occurrence;
// below 2^53, so it survives a JSON round trip through any tool.
std::uint64_t strokeJitterSeed(std::uint64_t paintingSeed, std::uint64_t identity, std::size_t occurrence);

// Hands out the seeds of strokes in paint order: give it every stroke, sculpts skipped.
class StrokeSeeder {
 public:
  explicit StrokeSeeder(std::uint64_t paintingSeed) : paintingSeed_(paintingSeed) {}
  // Counts `stroke` as painted and returns its seed.
  std::uint64_t next(const ScriptAction& stroke);

 private:
  std::uint64_t paintingSeed_;
  std::unordered_map<std::uint64_t, std::size_t> seen_;  // identity -> strokes so far
};

}  // namespace overcoat
