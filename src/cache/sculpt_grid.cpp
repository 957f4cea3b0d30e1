#include "cache/sculpt_grid.h"

#include "field/sculpt_kernel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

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

// Squared distance from p to a box (0 inside).
double boxDistanceSquared(const Vec3& p, const Aabb& box) {
  return (box.lo - p).cwiseMax(p - box.hi).cwiseMax(0.0).squaredNorm();
}

}  // namespace

SculptGrid::SculptGrid(const ProxyField& exact, const VoxelLattice& lattice, const FixedPoint& fixed,
                       double minGridRadiusVoxels)
    : exact_(exact), lattice_(lattice), fixed_(fixed), minRadiusWorld_(minGridRadiusVoxels * lattice.h) {}

SculptGrid::Kernel SculptGrid::makeKernel(const SculptStroke& s, std::uint64_t serial, bool onGrid) {
  Kernel k;
  k.stroke = s;
  k.serial = serial;
  k.onGrid = onGrid;
  k.support = s.supportBounds();
  const std::vector<Vec3>& pts = s.pointsWorld;
  const std::size_t segments = std::max<std::size_t>(1, pts.size() - 1);
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec3& a = pts[i];
    const Vec3& b = pts.size() > 1 ? pts[i + 1] : a;
    const double len2 = (b - a).squaredNorm();
    k.segments.push_back({a, b - a, len2 > 0.0 ? 1.0 / len2 : 0.0});
  }
  for (std::size_t first = 0; first < segments; first += kRunSegments) {
    Aabb box;
    for (std::size_t i = first; i < std::min(first + kRunSegments, segments); ++i) {
      box.extend(k.segments[i].a);
      box.extend(k.segments[i].a + k.segments[i].ab);
    }
    k.runBoxes.push_back(box);
  }
  return k;
}

namespace {

// The running closest point of a centerline: squared distance, segment number, point.
struct Closest {
  double d2;
  std::size_t k;
  Vec3 q;
};

// Segment k tried against the closest so far; ties go to the lower number, so the result does
// not depend on the order the segments are tried in.
[[gnu::always_inline]] inline void tryClosest(const Vec3& p, const Vec3& a, const Vec3& ab, double invLength2,
                                              std::size_t k, Closest& best) {
  const double t = std::clamp((p - a).dot(ab) * invLength2, 0.0, 1.0);
  const Vec3 q = a + t * ab;
  const double d2 = (p - q).squaredNorm();
  if (d2 < best.d2 || (d2 == best.d2 && k < best.k)) best = {d2, k, q};
}

}  // namespace

SculptContribution SculptGrid::Kernel::contribution(const Vec3& p, double d2, const Vec3& q) const {
  SculptContribution c;
  c.inside = true;
  const double r = std::sqrt(d2);
  c.value = stroke.amplitude * sculptKernel(r, stroke.radius);
  if (r > 0.0) c.gradient = stroke.amplitude * sculptKernelDerivative(r, stroke.radius) * (p - q) / r;
  return c;
}

SculptContribution SculptGrid::Kernel::at(const Vec3& p, std::size_t* hint) const {
  // A hint (the previous voxel's closest segment) only makes the run tests prune sooner.
  const std::size_t count = segments.size();
  Closest best{stroke.radius * stroke.radius, count, Vec3::Zero()};
  if (hint && *hint < count) {
    const Segment& s = segments[*hint];
    tryClosest(p, s.a, s.ab, s.invLength2, *hint, best);
  }
  for (std::size_t r = 0; r < runBoxes.size(); ++r) {
    if (boxDistanceSquared(p, runBoxes[r]) > best.d2) continue;
    const std::size_t end = std::min((r + 1) * kRunSegments, count);
    for (std::size_t k = r * kRunSegments; k < end; ++k) {
      const Segment& s = segments[k];
      tryClosest(p, s.a, s.ab, s.invLength2, k, best);
    }
  }
  if (best.k == count) return {};
  if (hint) *hint = best.k;
  return contribution(p, best.d2, best.q);
}

SculptContribution SculptGrid::Kernel::at(const Vec3& p, const std::uint32_t* list, std::size_t n) const {
  Closest best{stroke.radius * stroke.radius, segments.size(), Vec3::Zero()};
  for (std::size_t i = 0; i < n; ++i) {
    const Segment& s = segments[list[i]];
    tryClosest(p, s.a, s.ab, s.invLength2, list[i], best);
  }
  if (best.k == segments.size()) return {};
  return contribution(p, best.d2, best.q);
}

bool SculptGrid::Kernel::reaches(const Aabb& box) const {
  if (!support.intersects(box)) return false;
  for (const Aabb& run : runBoxes)
    if (run.expanded(stroke.radius).intersects(box)) return true;
  return false;
}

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
  return static_cast<std::size_t>(std::count_if(applied_.begin(), applied_.end(), [](const Kernel& k) { return k.onGrid; }));
}

std::uint64_t SculptGrid::applyKernel(LeafStore& leaves, const Kernel& kernel, int direction) const {
  std::vector<CacheLeaf*> reached;
  leaves.forEachMeeting(lattice_, kernel.support, [&](CacheLeaf& leaf) {
    if (kernel.reaches(leafRegion(lattice_, leaf))) reached.push_back(&leaf);
  });
  std::atomic<std::uint64_t> updated{0};
  // Leaves are independent; isolated so that a worker waiting here runs none of the
  // caller's other tasks (which could wait for the lock the caller holds).
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, reached.size()), [&](const tbb::blocked_range<std::size_t>& range) {
      std::uint64_t local = 0;
      for (std::size_t i = range.begin(); i != range.end(); ++i) {
        CacheLeaf& leaf = *reached[i];
        // Only the leaf's voxels inside the support's box, in z-fastest order so that each
        // voxel's closest segment is its neighbour's.
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
          const double from = (kernel.support.lo[a] - lattice_.originWorld[a]) * lattice_.invH - leaf.origin[a];
          const double to = (kernel.support.hi[a] - lattice_.originWorld[a]) * lattice_.invH - leaf.origin[a];
          lo[a] = std::max(0, static_cast<int>(std::floor(std::max(from, -1.0))));
          hi[a] = std::min(kLeafDim - 1, static_cast<int>(std::ceil(std::min(to, double(kLeafDim)))));
        }
        std::size_t hint = ~std::size_t(0);
        for (int x = lo[0]; x <= hi[0]; ++x)
          for (int y = lo[1]; y <= hi[1]; ++y)
            for (int z = lo[2]; z <= hi[2]; ++z) {
              const int offset = (x << 6) | (y << 3) | z;
              if (!CacheLeaf::bit(leaf.filled, offset)) continue;
              const Vec3 p = lattice_.voxelWorld(leaf.origin[0] + x, leaf.origin[1] + y, leaf.origin[2] + z);
              const SculptContribution c = kernel.at(p, &hint);
              if (!c.inside) continue;
              VoxelSample& v = leaf.voxels[offset];
              addWrapped(v.value, -std::int64_t(direction) * fixed_.value(c.value));
              for (int k = 0; k < 3; ++k)
                addWrapped(v.gradient[k], -std::int64_t(direction) * FixedPoint::gradient(c.gradient[k]));
              ++local;
            }
      }
      updated.fetch_add(local, std::memory_order_relaxed);
    });
  });
  return updated.load();
}

SculptSyncReport SculptGrid::sync(LeafStore& leaves) {
  SculptSyncReport report;
  if (!stale()) return report;
  const std::uint64_t revision = exact_.revision();
  const std::vector<std::uint64_t>& serials = exact_.sculptSerials();
  const std::vector<SculptStroke>& strokes = exact_.sculpts();
  std::size_t common = 0;
  while (common < applied_.size() && common < serials.size() && applied_[common].serial == serials[common]) ++common;

  bool narrowChanged = false;
  const bool removedAny = applied_.size() > common;
  while (applied_.size() > common) {
    const Kernel& k = applied_.back();
    report.changedSupportsWorld.push_back(k.support);
    if (k.onGrid) {
      report.voxelsUpdated += applyKernel(leaves, k, -1);
      ++report.kernelsApplied;
    } else {
      narrowChanged = true;
    }
    applied_.pop_back();
  }
  for (std::size_t i = common; i < strokes.size(); ++i) {
    applied_.push_back(makeKernel(strokes[i], serials[i], holdsOnGrid(strokes[i])));
    const Kernel& k = applied_.back();
    report.changedSupportsWorld.push_back(k.support);
    if (k.onGrid) {
      report.voxelsUpdated += applyKernel(leaves, k, +1);
      ++report.kernelsApplied;
    } else {
      narrowChanged = true;
    }
  }
  if (narrowChanged) rebuildNarrow();
  // The leaves under the changed supports: what they keep of the kernels, and their band
  // decisions, which depended on the kernels. Kernels only added: each is noted where it
  // reaches; any taken back: those leaves are refreshed from the index.
  const auto forLeavesMeeting = [&](const Aabb& box, const auto& visit) {
    std::vector<CacheLeaf*> found;
    leaves.forEachMeeting(lattice_, box, [&](CacheLeaf& leaf) { found.push_back(&leaf); });
    tbb::this_task_arena::isolate(
        [&] { tbb::parallel_for(std::size_t(0), found.size(), [&](std::size_t i) { visit(*found[i]); }); });
  };
  if (!removedAny) {
    for (std::size_t i = common; i < applied_.size(); ++i)
      forLeavesMeeting(applied_[i].support, [&](CacheLeaf& leaf) {
        noteKernel(leaf, leafRegion(lattice_, leaf), static_cast<std::uint32_t>(i));
        leaf.forgetBand();
      });
  } else {
    for (const Aabb& box : report.changedSupportsWorld)
      forLeavesMeeting(box, [&](CacheLeaf& leaf) {
        refreshLeaf(leaf);
        leaf.forgetBand();
      });
  }
  revision_.store(revision, std::memory_order_release);
  return report;
}

void SculptGrid::rebuildNarrow() {
  narrow_.clear();
  double radiusSum = 0.0;
  for (const Kernel& k : applied_)
    if (!k.onGrid) {
      narrow_.push_back(k.stroke);
      radiusSum += k.stroke.radius;
    }
  narrowIndex_ = SculptIndex(narrow_.empty() ? 1.0 : std::max(2.0 * radiusSum / double(narrow_.size()), 1e-9));
  for (std::size_t i = 0; i < narrow_.size(); ++i) narrowIndex_.add(static_cast<std::uint32_t>(i), narrow_[i]);
}

double SculptGrid::safeApproach(const CacheLeaf& leaf, const Vec3& p, double proxyGap) const {
  if (leaf.narrowLipschitz > 0.0) return 0.0;
  const double gap = std::abs(proxyGap);
  // The kernels that can close the gap, with their distance from p (over the leaf's
  // segments: the others are beyond R of every point of the region).
  struct Near {
    double k, radius, distance;
  };
  constexpr std::size_t kMaxNear = 64;
  Near near[kMaxNear];
  std::size_t count = 0;
  const std::vector<std::uint32_t>& list = leaf.gridKernels;
  for (std::size_t i = 0; i < list.size(); i += 2 + list[i + 1]) {
    const Kernel& kernel = applied_[list[i]];
    const double k = kernel.stroke.amplitude;
    if (!(proxyGap > 0.0 ? k > 0.0 : k < 0.0)) continue;
    if (count == kMaxNear) return std::max(0.0, gap - leaf.sculptBound);
    Closest best{std::numeric_limits<double>::infinity(), kernel.segments.size(), Vec3::Zero()};
    for (std::size_t n = 0; n < list[i + 1]; ++n) {
      const Kernel::Segment& s = kernel.segments[list[i + 2 + n]];
      tryClosest(p, s.a, s.ab, s.invLength2, list[i + 2 + n], best);
    }
    near[count++] = {std::abs(k), kernel.stroke.radius, std::sqrt(best.d2)};
  }
  // Within distance delta of p the kernels close the gap by at most B(delta), f_P by delta.
  const auto kernelsWithin = [&](double delta) {
    double b = 0.0;
    for (std::size_t i = 0; i < count; ++i) b += near[i].k * sculptKernel(std::max(0.0, near[i].distance - delta), near[i].radius);
    return b;
  };
  // B grows with delta, so gap - B(gap) is safe; so is any delta with delta + B(delta) <= gap.
  double best = gap - kernelsWithin(gap);
  for (const double delta : {0.5 * gap, 0.25 * gap})
    if (delta > best && delta + kernelsWithin(delta) <= gap) best = delta;
  return std::max(0.0, best);
}

SculptBounds SculptGrid::regionBound(const Vec3& centre, double halfDiagonal, const Aabb& box) const {
  SculptBounds bound;
  exact_.sculptIndex().forEachCandidateIn(box, [&](std::uint32_t id) {
    const Kernel& k = applied_[id];
    if (!k.support.intersects(box)) return;
    (k.stroke.amplitude > 0.0 ? bound.raising : bound.digging) += kernelBoundOver(k.stroke, centre, halfDiagonal);
  });
  return bound;
}

void SculptGrid::noteKernel(CacheLeaf& leaf, const Aabb& box, std::uint32_t id) const {
  const Kernel& k = applied_[id];
  if (!k.support.intersects(box)) return;
  const Vec3 centre = lattice_.regionCentreWorld(leaf.origin[0], leaf.origin[1], leaf.origin[2], kLeafDim);
  leaf.sculptBound += kernelBoundOver(k.stroke, centre, lattice_.regionHalfDiagonalWorld(kLeafDim));
  if (!k.onGrid) {
    leaf.narrowLipschitz += std::abs(k.stroke.amplitude) * sculptKernelLipschitz(k.stroke.radius);
    return;
  }
  // The segments whose support meets the box: every segment within R of a voxel there.
  const std::size_t at = leaf.gridKernels.size();
  leaf.gridKernels.push_back(id);
  leaf.gridKernels.push_back(0);
  for (std::size_t s = 0; s < k.segments.size(); ++s) {
    Aabb capsule;
    capsule.extend(k.segments[s].a);
    capsule.extend(k.segments[s].a + k.segments[s].ab);
    if (capsule.expanded(k.stroke.radius).intersects(box)) leaf.gridKernels.push_back(static_cast<std::uint32_t>(s));
  }
  leaf.gridKernels[at + 1] = static_cast<std::uint32_t>(leaf.gridKernels.size() - at - 2);
  if (leaf.gridKernels[at + 1] == 0) leaf.gridKernels.resize(at);
}

void SculptGrid::refreshLeaf(CacheLeaf& leaf) const {
  const Aabb box = leafRegion(lattice_, leaf);
  leaf.sculptBound = 0.0;
  leaf.narrowLipschitz = 0.0;
  leaf.gridKernels.clear();
  exact_.sculptIndex().forEachCandidateIn(box, [&](std::uint32_t id) { noteKernel(leaf, box, id); });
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
    const SculptContribution c = applied_[list[i]].at(p, &list[i + 2], list[i + 1]);
    if (!c.inside) continue;
    addWrapped(v.value, -std::int64_t(fixed_.value(c.value)));
    for (int k = 0; k < 3; ++k) addWrapped(v.gradient[k], -std::int64_t(FixedPoint::gradient(c.gradient[k])));
  }
}

}  // namespace overcoat
