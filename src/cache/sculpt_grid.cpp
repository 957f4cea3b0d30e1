#include "cache/sculpt_grid.h"

#include "field/sculpt_kernel.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace overcoat {
namespace {

// Wrapping integer update (the sum of kernels is exact modulo 2^32 and never near the limits).
void addWrapped(std::int32_t& target, std::int64_t delta) {
  target = static_cast<std::int32_t>(static_cast<std::uint32_t>(target) + static_cast<std::uint32_t>(delta));
}

// The region a leaf's cells cover (its voxels and one more layer on the + sides).
Aabb leafRegion(const VoxelLattice& lattice, const CacheLeaf& leaf) {
  return lattice.regionBoxWorld(leaf.origin[0], leaf.origin[1], leaf.origin[2], kLeafDim);
}

// Kernel s's |K| C at the nearest approach of a region (centre, half diagonal) to its
// centerline: a bound on |K C| over the region.
double kernelBoundOver(const SculptStroke& s, const Vec3& centre, double halfDiagonal) {
  return std::abs(s.amplitude) * sculptKernel(std::max(0.0, polylineDistance(centre, s) - halfDiagonal), s.radius);
}

// The segments of s whose support meets boxWorld, appended to out; returns how many.
std::uint32_t segmentsMeeting(const SculptStroke& s, const Aabb& box, std::vector<std::uint32_t>& out) {
  const std::size_t segments = std::max<std::size_t>(1, s.pointsWorld.size() - 1);
  std::uint32_t n = 0;
  for (std::uint32_t k = 0; k < segments; ++k) {
    Aabb capsule;
    capsule.extend(s.pointsWorld[k]);
    capsule.extend(s.pointsWorld.size() > 1 ? s.pointsWorld[k + 1] : s.pointsWorld[k]);
    if (capsule.expanded(s.radius).intersects(box)) {
      out.push_back(k);
      ++n;
    }
  }
  return n;
}

}  // namespace

SculptGrid::SculptGrid(const ProxyField& exact, const VoxelLattice& lattice, const FixedPoint& fixed,
                       double minGridRadiusVoxels)
    : exact_(exact), lattice_(lattice), fixed_(fixed), minRadiusWorld_(minGridRadiusVoxels * lattice.h) {}

bool SculptGrid::holdsOnGrid(const SculptStroke& s) const {
  // The interpolant reproduces quadratics, but C(r, R) has a jump of 6 |K| / R^2 in its second
  // derivative at r = R, so its error there grows with |K| / R^2 (about 0.15 |K| h^2 / R^2 at
  // most on single kernels, measured). Only kernels narrower than a few voxels stay exact:
  // treating tall ones (|K| of several R, which measuring K on a steep sculpted field gives)
  // exactly too made a 1,000-sculpt session 2.8x slower for a max error of 0.36 instead of
  // 0.56 voxel, with p99 within the tolerance either way.
  return s.radius >= minRadiusWorld_;
}

std::size_t SculptGrid::gridKernels() const {
  return static_cast<std::size_t>(std::count(onGrid_.begin(), onGrid_.end(), char(1)));
}

std::uint64_t SculptGrid::applyKernel(LeafStore& leaves, const SculptStroke& s, int direction) const {
  const Aabb support = s.supportBounds();
  std::uint64_t updated = 0;
  std::vector<std::uint32_t> segments;
  leaves.forEachMeeting(lattice_, support, [&](CacheLeaf& leaf) {
    // The segment list the leaf's fills use (refreshLeaf), so both give the same integers.
    segments.clear();
    if (segmentsMeeting(s, leafRegion(lattice_, leaf), segments) == 0) return;
    for (int w = 0; w < 8; ++w) {
      std::uint64_t bits = leaf.filled[w].load(std::memory_order_relaxed);
      while (bits) {
        const int offset = w * 64 + std::countr_zero(bits);
        bits &= bits - 1;
        const Vec3 p = lattice_.voxelWorld(leaf.origin[0] + (offset >> 6), leaf.origin[1] + ((offset >> 3) & 7),
                                           leaf.origin[2] + (offset & 7));
        const SculptContribution c = sculptStrokeContribution(p, s, segments.data(), segments.size());
        if (!c.inside) continue;
        VoxelSample& v = leaf.voxels[offset];
        addWrapped(v.value, -std::int64_t(direction) * fixed_.value(c.value));
        for (int k = 0; k < 3; ++k) addWrapped(v.gradient[k], -std::int64_t(direction) * FixedPoint::gradient(c.gradient[k]));
        ++updated;
      }
    }
  });
  return updated;
}

SculptSyncReport SculptGrid::sync(LeafStore& leaves) {
  SculptSyncReport report;
  if (!stale()) return report;
  const std::uint64_t revision = exact_.revision();
  const std::vector<std::uint64_t>& serials = exact_.sculptSerials();
  const std::vector<SculptStroke>& strokes = exact_.sculpts();
  std::size_t common = 0;
  while (common < applied_.size() && common < serials.size() && appliedSerials_[common] == serials[common]) ++common;

  bool narrowChanged = false;
  while (applied_.size() > common) {
    const SculptStroke& s = applied_.back();
    report.changedSupportsWorld.push_back(s.supportBounds());
    if (onGrid_.back()) {
      report.voxelsUpdated += applyKernel(leaves, s, -1);
      ++report.kernelsApplied;
    } else {
      narrowChanged = true;
    }
    applied_.pop_back();
    appliedSerials_.pop_back();
    onGrid_.pop_back();
    supports_.pop_back();
  }
  for (std::size_t i = common; i < strokes.size(); ++i) {
    const SculptStroke& s = strokes[i];
    const bool grid = holdsOnGrid(s);
    report.changedSupportsWorld.push_back(s.supportBounds());
    if (grid) {
      report.voxelsUpdated += applyKernel(leaves, s, +1);
      ++report.kernelsApplied;
    } else {
      narrowChanged = true;
    }
    applied_.push_back(s);
    appliedSerials_.push_back(serials[i]);
    onGrid_.push_back(grid ? 1 : 0);
    supports_.push_back(s.supportBounds());
  }
  if (narrowChanged) rebuildNarrow();
  for (const Aabb& box : report.changedSupportsWorld)
    leaves.forEachMeeting(lattice_, box, [&](CacheLeaf& leaf) {
      refreshLeaf(leaf);
      leaf.forgetBand();  // its band decision depended on the kernels
    });
  revision_.store(revision, std::memory_order_release);
  return report;
}

void SculptGrid::rebuildNarrow() {
  narrow_.clear();
  double radiusSum = 0.0;
  for (std::size_t i = 0; i < applied_.size(); ++i)
    if (!onGrid_[i]) {
      narrow_.push_back(applied_[i]);
      radiusSum += applied_[i].radius;
    }
  narrowIndex_ = SculptIndex(narrow_.empty() ? 1.0 : std::max(2.0 * radiusSum / double(narrow_.size()), 1e-9));
  for (std::size_t i = 0; i < narrow_.size(); ++i) narrowIndex_.add(static_cast<std::uint32_t>(i), narrow_[i]);
}

double SculptGrid::regionBound(const Vec3& centre, double halfDiagonal, const Aabb& box) const {
  double bound = 0.0;
  exact_.sculptIndex().forEachCandidateIn(box, [&](std::uint32_t id) {
    if (!supports_[id].intersects(box)) return;
    bound += kernelBoundOver(applied_[id], centre, halfDiagonal);
  });
  return bound;
}

void SculptGrid::refreshLeaf(CacheLeaf& leaf) const {
  const Aabb box = leafRegion(lattice_, leaf);
  const Vec3 centre = lattice_.regionCentreWorld(leaf.origin[0], leaf.origin[1], leaf.origin[2], kLeafDim);
  const double halfDiagonal = lattice_.regionHalfDiagonalWorld(kLeafDim);
  leaf.sculptBound = 0.0;
  leaf.narrowLipschitz = 0.0;
  leaf.gridKernels.clear();
  exact_.sculptIndex().forEachCandidateIn(box, [&](std::uint32_t id) {
    if (!supports_[id].intersects(box)) return;
    const SculptStroke& s = applied_[id];
    leaf.sculptBound += kernelBoundOver(s, centre, halfDiagonal);
    if (!onGrid_[id]) {
      leaf.narrowLipschitz += std::abs(s.amplitude) * sculptKernelLipschitz(s.radius);
      return;
    }
    const std::size_t at = leaf.gridKernels.size();
    leaf.gridKernels.push_back(id);
    leaf.gridKernels.push_back(0);
    leaf.gridKernels[at + 1] = segmentsMeeting(s, box, leaf.gridKernels);
    if (leaf.gridKernels[at + 1] == 0) leaf.gridKernels.resize(at);
  });
}

double SculptGrid::narrowLipschitzIn(const Aabb& box) const {
  double sum = 0.0;
  if (narrow_.empty()) return sum;
  narrowIndex_.forEachCandidateIn(box, [&](std::uint32_t id) {
    if (narrow_[id].supportBounds().intersects(box))
      sum += std::abs(narrow_[id].amplitude) * sculptKernelLipschitz(narrow_[id].radius);
  });
  return sum;
}

void SculptGrid::subtractGridKernels(const Vec3& p, const CacheLeaf& leaf, VoxelSample& v) const {
  const std::vector<std::uint32_t>& list = leaf.gridKernels;
  for (std::size_t i = 0; i < list.size(); i += 2 + list[i + 1]) {
    const SculptContribution c = sculptStrokeContribution(p, applied_[list[i]], &list[i + 2], list[i + 1]);
    if (!c.inside) continue;
    addWrapped(v.value, -std::int64_t(fixed_.value(c.value)));
    for (int k = 0; k < 3; ++k) addWrapped(v.gradient[k], -std::int64_t(FixedPoint::gradient(c.gradient[k])));
  }
}

}  // namespace overcoat
