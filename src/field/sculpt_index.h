#pragma once
// Spatial index over the sculpt strokes' supports: a sparse uniform grid whose cells list
// the polyline segments whose support overlaps them, so a query evaluates only the strokes
// near it (DESIGN.md §2: thousands of strokes must not cost thousands of evaluations).

#include <cstdint>
#include <functional>
#include <limits>
#include <unordered_map>
#include <vector>

#include "field/sculpt_stroke.h"

namespace overcoat {

// Sum of the sculpt contributions at one point.
struct SculptEvaluation {
  double value = 0.0;                // sum_j K_j C(r_j, R_j), field units
  Vec3 gradient = Vec3::Zero();      // sum_j K_j grad C(r_j, R_j)
  double lipschitz = 0.0;            // sum over strokes whose support holds x of |K_j| 3/(2 R_j)
  int contributing = 0;              // strokes whose support holds x
};

// One stroke's K C(r, R) and K grad C at a point (paper eqs. 5, 8); inside: r < R.
struct SculptContribution {
  bool inside = false;
  double value = 0.0;
  Vec3 gradient = Vec3::Zero();
};

// Stroke s's contribution at pWorld, r the distance to its whole polyline, by brute force
// over its segments: what the cache's own evaluation (cache/sculpt_grid.h) is tested against.
SculptContribution sculptStrokeContribution(const Vec3& pWorld, const SculptStroke& s);

// Distance (world units) from pWorld to the stroke's polyline.
double polylineDistance(const Vec3& pWorld, const SculptStroke& s);

// What a sphere-tracing step needs from the sculpts at one point (paper eq. 9).
struct SculptStepBound {
  double lipschitz = 0.0;        // sum of |K_j| 3/(2 R_j) over strokes holding x or nearly
  double supportDistance = 0.0;  // lower bound (world units) on the distance to every support
                                 // that does not hold x; infinite when there are none
};

class SculptIndex {
 public:
  // cellSize: edge of a grid cell, world units (> 0); about the typical sculpt radius.
  explicit SculptIndex(double cellSize);

  // Adds stroke number `id` (its position in the caller's list). Ids must increase.
  // Throws ArgumentError for a non-positive radius or non-finite points.
  void add(std::uint32_t id, const SculptStroke& stroke);
  void clear();

  // Evaluates the strokes of `strokes` (indexed by the ids given to add) at pWorld. When
  // `perStroke` is given it also receives each contributing stroke's id, K C and K grad C.
  using ContributionSink = std::function<void(std::uint32_t id, double value, const Vec3& gradient)>;
  SculptEvaluation evaluate(const Vec3& pWorld, const std::vector<SculptStroke>& strokes,
                            const ContributionSink* perStroke = nullptr) const;

  // Calls visit(id) once for every stroke whose support may hold pWorld (a superset).
  void forEachCandidate(const Vec3& pWorld, const std::function<void(std::uint32_t id)>& visit) const;
  // Calls visit(id) once for every stroke whose support may meet boxWorld (a superset).
  void forEachCandidateIn(const Aabb& boxWorld, const std::function<void(std::uint32_t id)>& visit) const;

  // Same, by looping over every stroke: the reference for tests.
  static SculptEvaluation evaluateBruteForce(const Vec3& pWorld, const std::vector<SculptStroke>& strokes);

  // Lipschitz sum and support distance at pWorld. `gapField` is |f - level|: when
  // gap / (1 + L) from p's own cell is below the distance to its walls, that cell decides;
  // otherwise the 3x3x3 cells around p are read (supports listed in none of them are at
  // least one cell away). Strokes within holdMargin() of their support count as holding
  // pWorld, so a tracer enters supports rather than crawling towards them.
  SculptStepBound stepBound(const Vec3& pWorld, const std::vector<SculptStroke>& strokes,
                            double gapField = std::numeric_limits<double>::infinity()) const;
  // Exact support distance by looping over every stroke, counting strokes within
  // holdMarginWorld of their support as holding pWorld: the reference for tests.
  static SculptStepBound stepBoundBruteForce(const Vec3& pWorld, const std::vector<SculptStroke>& strokes,
                                             double holdMarginWorld);
  // How near its support a stroke counts as holding a point in stepBound (world units).
  double holdMargin() const { return 0.25 * cellSize_; }

  double cellSize() const { return cellSize_; }
  std::size_t cellCount() const { return cells_.size(); }
  std::size_t largeStrokeCount() const { return large_.size(); }

 private:
  struct Entry {
    std::uint32_t stroke;
    std::uint32_t segment;  // segment k joins points k and k+1 (k = 0 for a dab)
    // A sphere holding the segment's support, kept beside the entry: evaluate() skips a
    // segment whose sphere misses the point without loading the stroke's points, which is
    // what an entry mostly costs (a cache miss) on a canvas of thousands of sculpts.
    float centre[3];        // the segment's midpoint, world units
    float reach2;           // at least (R + half its length + the centre's rounding)^2
    bool mayReach(const Vec3& p) const {
      const double dx = p.x() - centre[0], dy = p.y() - centre[1], dz = p.z() - centre[2];
      return dx * dx + dy * dy + dz * dz <= double(reach2);
    }
  };
  using StepBoundSink = std::function<void(std::uint32_t stroke, double segmentDistance)>;
  void accumulateCell(int x, int y, int z, const Vec3& p, const std::vector<SculptStroke>& strokes,
                      const StepBoundSink& sink) const;
  std::uint64_t key(int x, int y, int z) const;
  Eigen::Vector3i cellOf(const Vec3& p) const;

  double cellSize_;
  std::unordered_map<std::uint64_t, std::vector<Entry>> cells_;
  // Strokes whose support spans more than kMaxCellsPerAxis cells: evaluated at every query
  // instead of filling (R / cell)^3 cells.
  std::vector<std::uint32_t> large_;
  static constexpr int kMaxCellsPerAxis = 32;
};

}  // namespace overcoat
