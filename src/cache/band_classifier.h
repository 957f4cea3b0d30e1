#pragma once
// Which leaves and blocks of the lattice lie outside every active band: no query there is
// served from the grid (the exact field answers), and no crossing of an active level lies
// there (the tracer skips them). Decided from the proxy distance f_P at the region's centre
// (1-Lipschitz) and a bound on the sculpt kernels over the region: F = f_P - S stays more
// than band + sqrt(3) voxels from every active level everywhere in the region.
//
// Not thread-safe by itself: read under the cache's shared lock, changed under its exclusive lock.

#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "cache/voxel_lattice.h"
#include "cache/sculpt_grid.h"
#include "field/proxy_field.h"

namespace overcoat {

class BandClassifier {
 public:
  // bandHalfWidthVoxels: queries within this of an active level are served from the grid.
  BandClassifier(const VoxelLattice& lattice, double bandHalfWidthVoxels);

  // Outside every active band (known so far); false also when not yet decided.
  bool leafOutside(std::uint64_t leafKey) const { return rejectedLeaves_.count(leafKey) != 0; }
  bool blockOutside(std::uint64_t blockKey) const {
    const auto it = blocks_.find(blockKey);
    return it != blocks_.end() && it->second;
  }
  bool blockDecided(std::uint64_t blockKey) const { return blocks_.count(blockKey) != 0; }

  // The decisions themselves (an exact sample each); they change nothing.
  bool leafIsOutside(const ProxyField& exact, const SculptGrid& sculpts, std::uint64_t leafKey,
                     const std::vector<double>& levels) const;
  bool blockIsOutside(const ProxyField& exact, const SculptGrid& sculpts, std::uint64_t blockKey,
                      const std::vector<double>& levels) const;

  void rejectLeaf(std::uint64_t leafKey) { rejectedLeaves_.insert(leafKey); }
  void decideBlock(std::uint64_t blockKey, bool outside) { blocks_.emplace(blockKey, outside); }

  // Forgets the decisions a change of the field inside boxWorld (a sculpt support) could
  // overturn: those of the regions that meet it.
  void forgetNear(const Aabb& boxWorld);
  // Forgets everything (active levels were removed).
  void clear();
  // Forgets the outside decisions only: levels were added, and a region within a band of
  // the old levels is within one of the new.
  void forgetOutside();
  // True when no decision made for the levels `before` changes for `after`, which holds them
  // all: each added level lies between two of `before` closer together than the span of any
  // region's test (a leaf's: its diagonal plus twice the margin), so every span holding it
  // holds one of them too. Both sorted.
  bool decisionsHoldWhenAdding(const std::vector<double>& before, const std::vector<double>& after) const;

  std::size_t rejectedLeafCount() const { return rejectedLeaves_.size(); }
  std::size_t memoryBytes() const;
  // How far (voxels) from an active level a level may be and still be traced through the
  // skipped regions: their tests leave this much margin.
  double levelMarginVoxels() const { return bandVoxels_ - 0.2; }

 private:
  bool outside(const ProxyField& exact, const SculptGrid& sculpts, std::uint64_t key, int log2,
               const std::vector<double>& levels) const;

  VoxelLattice lattice_;
  double bandVoxels_;
  std::unordered_set<std::uint64_t> rejectedLeaves_;
  std::unordered_map<std::uint64_t, bool> blocks_;  // block key -> whole block outside
};

}  // namespace overcoat
