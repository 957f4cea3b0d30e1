#pragma once
// The sculpt kernels as the cache holds them (DESIGN.md §3). Kernels are additive: a kernel
// wide enough for the grid is subtracted, in fixed point, from the filled voxels of the leaves
// its support touches when it is added, and added back when it is removed (undo); a voxel
// filled later gets every grid kernel at once. Nothing is refilled: the proxy distance under a
// sculpt does not change. Kernels narrower than minGridRadiusVoxels are not representable by
// the interpolant and are evaluated exactly at each query instead.
//
// sync() runs under the cache's exclusive lock; the const members under its shared lock.

#include <atomic>
#include <cstdint>
#include <vector>

#include "cache/cell_interpolant.h"
#include "cache/leaf_store.h"
#include "field/proxy_field.h"

namespace overcoat {

struct SculptSyncReport {
  std::vector<Aabb> changedSupportsWorld;  // supports of the kernels added or removed
  std::uint64_t kernelsApplied = 0;         // grid kernels added or taken back
  std::uint64_t voxelsUpdated = 0;          // filled voxels those changed
};

struct SculptBounds {
  double raising = 0.0;  // world units, >= 0
  double digging = 0.0;  // world units, >= 0
};

class SculptGrid {
 public:
  // exact must outlive the grid. minGridRadiusVoxels: the narrowest kernel the grid holds.
  SculptGrid(const ProxyField& exact, const VoxelLattice& lattice, const FixedPoint& fixed, double minGridRadiusVoxels);

  // True when the exact field's sculpts changed since the last sync.
  bool stale() const { return exact_.revision() != revision_.load(std::memory_order_acquire); }
  // Brings the leaves in line with the exact field's sculpts.
  SculptSyncReport sync(LeafStore& leaves);

  // Subtracts every grid kernel's fixed-point value and gradient at pWorld, a voxel of `leaf`,
  // from s.
  void subtractGridKernels(const Vec3& pWorld, const CacheLeaf& leaf, VoxelSample& s) const;

  // Upper bounds (world units) on how far the kernels, grid and narrow, raise and dig the
  // surface over a region of the lattice (VoxelLattice::region*): over the kernels with K > 0
  // and K < 0 apart, each one's |K| C at the region's nearest approach to its centerline, so
  // that -digging <= S <= raising there. Valid once synced.
  SculptBounds regionBound(const Vec3& centreWorld, double halfDiagonalWorld, const Aabb& boxWorld) const;
  // A safe distance to move from pWorld (in `leaf`) along any path that stays in the leaf's
  // region, knowing that F - level = proxyGap - S with proxyGap = f_P(pWorld) - level: one
  // over which F - level keeps its sign. f_P moves by at most the distance; the kernels that
  // could close the gap (those raising F where proxyGap < 0, lowering it where > 0) by at most
  // |K| C(distance to their centerline less the distance moved). 0 when none is known (narrow
  // kernels in the leaf).
  double safeApproach(const CacheLeaf& leaf, const Vec3& pWorld, double proxyGap) const;
  // Sets what the leaf keeps of the kernels: sculptBound, narrowLipschitz, gridKernels.
  void refreshLeaf(CacheLeaf& leaf) const;

  // Kernels evaluated exactly at each query.
  bool hasNarrow() const { return !narrow_.empty(); }
  // Sum of |K| 3/(2R) over the narrow kernels whose support meets boxWorld: a bound on their
  // slope there.
  double narrowLipschitzIn(const Aabb& boxWorld) const;
  SculptEvaluation evaluateNarrow(const Vec3& pWorld) const { return narrowIndex_.evaluate(pWorld, narrow_); }

  std::size_t gridKernels() const;
  std::size_t narrowKernels() const { return narrow_.size(); }

 private:
  // A kernel as the grid holds it: a copy of its stroke (removal needs the stroke the field
  // no longer has), and its centerline cut into runs of a few segments with their boxes, so a
  // voxel far from a run skips its segments with one box test.
  struct Kernel {
    SculptStroke stroke;
    std::uint64_t serial = 0;
    bool onGrid = false;
    struct Segment {
      Vec3 a, ab;         // from a to a + ab, world units
      double invLength2;  // 1 / |ab|^2 (0 for a dab)
    };
    Aabb support;                   // everything within R of the centerline
    std::vector<Segment> segments;  // at least one
    std::vector<Aabb> runBoxes;     // run r: segments [r kRunSegments, (r + 1) kRunSegments)
    // K C and K grad C at pWorld, C of the distance to the whole centerline. Fills and
    // updates both evaluate this one function, so they add and take back the same integers.
    // hint: the segment to try first, updated to the closest (nullptr: none).
    SculptContribution at(const Vec3& pWorld, std::size_t* hint = nullptr) const;
    // The same from the n segments of `list`, which must hold every segment within R of
    // pWorld (a leaf's list, for the voxels of that leaf): the same closest segment, so the
    // same integers.
    SculptContribution at(const Vec3& pWorld, const std::uint32_t* list, std::size_t n) const;
    SculptContribution contribution(const Vec3& pWorld, double d2, const Vec3& q) const;
    // Whether the support can meet boxWorld (the runs' boxes grown by R).
    bool reaches(const Aabb& boxWorld) const;
  };
  static constexpr std::size_t kRunSegments = 4;
  static Kernel makeKernel(const SculptStroke& s, std::uint64_t serial, bool onGrid);

  bool holdsOnGrid(const SculptStroke& s) const;
  // Adds kernel `id` to what the leaf (its cells' region: box) keeps of the kernels.
  void noteKernel(CacheLeaf& leaf, const Aabb& boxWorld, std::uint32_t id) const;
  // Adds (sign -1: subtracts) kernel k over the filled voxels in reach of it, leaves in parallel.
  std::uint64_t applyKernel(LeafStore& leaves, const Kernel& k, int sign) const;
  void rebuildNarrow();

  const ProxyField& exact_;
  VoxelLattice lattice_;
  FixedPoint fixed_;
  double minRadiusWorld_;
  std::atomic<std::uint64_t> revision_{0};
  std::vector<Kernel> applied_;  // same positions as the exact field's sculpts once synced
  std::vector<SculptStroke> narrow_;
  SculptIndex narrowIndex_{1.0};
};

}  // namespace overcoat
