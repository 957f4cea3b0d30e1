#include "cache/band_classifier.h"

#include <algorithm>

namespace overcoat {
namespace {

constexpr double kSqrt3 = 1.7320508075688772;

Aabb regionBox(const VoxelLattice& lattice, std::uint64_t key, int log2) {
  const int dim = 1 << log2;
  return lattice.regionBoxWorld(unpackKeyAxis(key, 0) * dim, unpackKeyAxis(key, 1) * dim, unpackKeyAxis(key, 2) * dim, dim);
}

}  // namespace

BandClassifier::BandClassifier(const VoxelLattice& lattice, double bandHalfWidthVoxels)
    : lattice_(lattice), bandVoxels_(bandHalfWidthVoxels) {}

bool BandClassifier::outside(const ProxyField& exact, const SculptGrid& sculpts, std::uint64_t key, int log2,
                             const std::vector<double>& levels) const {
  if (levels.empty()) return true;
  const int dim = 1 << log2;
  const int x = unpackKeyAxis(key, 0) * dim, y = unpackKeyAxis(key, 1) * dim, z = unpackKeyAxis(key, 2) * dim;
  const Vec3 centre = lattice_.regionCentreWorld(x, y, z, dim);
  const double halfDiagonal = lattice_.regionHalfDiagonalWorld(dim);
  const double proxy = exact.sampleProxy(centre).value;
  // F = f_P - S over the region lies in [f_P(c) - L hd - S+, f_P(c) + L hd + S-], L the
  // proxy distance's slope bound, S+ and S- the bounds on the raising and the digging kernels
  // there: outside when no active level lies within the margin of that range.
  const double slope = exact.meshDistance().slopeBound();
  const double reach = slope * halfDiagonal;
  const double margin = (bandVoxels_ + slope * kSqrt3) * lattice_.h;
  const auto noLevelIn = [&](double lo, double hi) {
    const auto it = std::lower_bound(levels.begin(), levels.end(), lo);
    return it == levels.end() || *it > hi;
  };
  if (!noLevelIn(proxy - reach - margin, proxy + reach + margin)) return false;
  const SculptBounds s = sculpts.regionBound(centre, halfDiagonal, lattice_.regionBoxWorld(x, y, z, dim));
  return noLevelIn(proxy - reach - s.raising - margin, proxy + reach + s.digging + margin);
}

bool BandClassifier::leafIsOutside(const ProxyField& exact, const SculptGrid& sculpts, std::uint64_t key,
                                   const std::vector<double>& levels) const {
  return outside(exact, sculpts, key, kLeafLog2, levels);
}

bool BandClassifier::blockIsOutside(const ProxyField& exact, const SculptGrid& sculpts, std::uint64_t key,
                                    const std::vector<double>& levels) const {
  return outside(exact, sculpts, key, kBlockLog2, levels);
}

namespace {

std::uint64_t keyOf(std::uint64_t key) { return key; }
std::uint64_t keyOf(const std::pair<const std::uint64_t, bool>& entry) { return entry.first; }

// Erases from `set` (keys of regions of 2^log2 voxels) those whose region meets box: by
// walking the keys of the box when there are fewer of them than entries, else the entries.
template <typename Set>
void eraseMeeting(Set& set, const VoxelLattice& lattice, const Aabb& box, int log2) {
  if (set.empty()) return;
  int lo[3], hi[3];
  if (lattice.regionKeyRange(box, log2, lo, hi) < double(set.size())) {
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int z = lo[2]; z <= hi[2]; ++z) {
          const std::uint64_t key = packKey(x, y, z);
          if (set.count(key) && regionBox(lattice, key, log2).intersects(box)) set.erase(key);
        }
    return;
  }
  for (auto it = set.begin(); it != set.end();) {
    it = regionBox(lattice, keyOf(*it), log2).intersects(box) ? set.erase(it) : std::next(it);
  }
}

}  // namespace

void BandClassifier::forgetNear(const Aabb& box) {
  eraseMeeting(rejectedLeaves_, lattice_, box, kLeafLog2);
  eraseMeeting(blocks_, lattice_, box, kBlockLog2);
}

void BandClassifier::clear() {
  rejectedLeaves_.clear();
  blocks_.clear();
}

void BandClassifier::forgetOutside() {
  rejectedLeaves_.clear();
  for (auto it = blocks_.begin(); it != blocks_.end();) it = it->second ? blocks_.erase(it) : std::next(it);
}

bool BandClassifier::decisionsHoldWhenAdding(const std::vector<double>& before, const std::vector<double>& after) const {
  // The narrowest span a test checks for a level (outside()): a leaf's, with no sculpt bound
  // and a unit slope (a steeper proxy only widens it).
  const double span = 2.0 * (lattice_.regionHalfDiagonalWorld(1 << kLeafLog2) + (bandVoxels_ + kSqrt3) * lattice_.h);
  for (const double level : after) {
    const auto above = std::lower_bound(before.begin(), before.end(), level);
    if (above != before.end() && *above == level) continue;  // not added
    if (above == before.begin() || above == before.end()) return false;
    if (*above - *std::prev(above) >= 0.999 * span) return false;
  }
  return true;
}

std::size_t BandClassifier::memoryBytes() const {
  // Hash containers: about a key, a pointer and a bucket slot per entry.
  return (rejectedLeaves_.size() + blocks_.size()) * 3 * sizeof(void*);
}

}  // namespace overcoat
