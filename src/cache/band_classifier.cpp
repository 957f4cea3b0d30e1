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
  const auto above = std::lower_bound(levels.begin(), levels.end(), proxy);
  double gap = above == levels.end() ? proxy - levels.back() : *above - proxy;
  if (above != levels.begin()) gap = std::min(std::abs(gap), proxy - *std::prev(above));
  gap = std::abs(gap);
  // Everywhere in the region |F - l| >= |f_P(c) - l| - half diagonal - sculpt bound.
  const double margin = (bandVoxels_ + kSqrt3) * lattice_.h;
  if (gap - halfDiagonal <= margin) return false;
  return gap - halfDiagonal - sculpts.regionBound(centre, halfDiagonal, lattice_.regionBoxWorld(x, y, z, dim)) > margin;
}

bool BandClassifier::leafIsOutside(const ProxyField& exact, const SculptGrid& sculpts, std::uint64_t key,
                                   const std::vector<double>& levels) const {
  return outside(exact, sculpts, key, kLeafLog2, levels);
}

bool BandClassifier::blockIsOutside(const ProxyField& exact, const SculptGrid& sculpts, std::uint64_t key,
                                    const std::vector<double>& levels) const {
  return outside(exact, sculpts, key, kBlockLog2, levels);
}

void BandClassifier::forgetNear(const Aabb& box) {
  for (auto it = rejectedLeaves_.begin(); it != rejectedLeaves_.end();)
    it = regionBox(lattice_, *it, kLeafLog2).intersects(box) ? rejectedLeaves_.erase(it) : std::next(it);
  for (auto it = blocks_.begin(); it != blocks_.end();)
    it = regionBox(lattice_, it->first, kBlockLog2).intersects(box) ? blocks_.erase(it) : std::next(it);
}

void BandClassifier::clear() {
  rejectedLeaves_.clear();
  blocks_.clear();
}

std::size_t BandClassifier::memoryBytes() const {
  // Hash containers: about a key, a pointer and a bucket slot per entry.
  return (rejectedLeaves_.size() + blocks_.size()) * 3 * sizeof(void*);
}

}  // namespace overcoat
