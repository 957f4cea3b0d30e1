#pragma once
// Spatial index over the sculpt strokes' supports: a sparse uniform grid whose cells list
// the polyline segments whose support overlaps them, so a query evaluates only the strokes
// near it (DESIGN.md §2: thousands of strokes must not cost thousands of evaluations).

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "field/sculpt_stroke.h"

namespace overcoat {

// Sum of the sculpt contributions at one point.
struct SculptEvaluation {
  double value = 0.0;                // sum_j K_j C(r_j, R_j), field units
  Vec3 gradient = Vec3::Zero();      // sum_j K_j grad C(r_j, R_j)
  double lipschitz = 0.0;            // sum over strokes whose support holds x of |K_j| 3/(2 R_j)
  double supportDistance = 0.0;      // lower bound on the distance (world units) to every
                                     // support that does not hold x
  int contributing = 0;              // strokes whose support holds x
};

class SculptIndex {
 public:
  // cellSize: edge of a grid cell, world units (> 0); about the typical sculpt radius.
  explicit SculptIndex(double cellSize);

  // Adds stroke number `id` (its position in the caller's list). Ids must increase.
  // Throws ArgumentError for a non-positive radius or non-finite points.
  void add(std::uint32_t id, const SculptStroke& stroke);
  void clear();

  // Evaluates the strokes of `strokes` (indexed by the ids given to add) at pWorld.
  SculptEvaluation evaluate(const Vec3& pWorld, const std::vector<SculptStroke>& strokes) const;

  // Same, by looping over every stroke: the reference for tests.
  static SculptEvaluation evaluateBruteForce(const Vec3& pWorld, const std::vector<SculptStroke>& strokes);

  double cellSize() const { return cellSize_; }
  std::size_t cellCount() const { return cells_.size(); }

 private:
  struct Entry {
    std::uint32_t stroke;
    std::uint32_t segment;  // segment k joins points k and k+1 (k = 0 for a dab)
  };
  std::uint64_t key(int x, int y, int z) const;
  Eigen::Vector3i cellOf(const Vec3& p) const;

  double cellSize_;
  std::unordered_map<std::uint64_t, std::vector<Entry>> cells_;
};

}  // namespace overcoat
