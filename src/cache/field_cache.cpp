#include "cache/field_cache.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <unordered_set>

#include "cache/band_prefill.h"
#include "cache/field_cache_impl.h"
#include "util/error.h"

namespace overcoat {
namespace {

// A cell's corners may lie in eight leaves, each allocated in a round of its own, after its
// own leaf's band decision. A point whose leaves keep vanishing (evicted by other threads)
// past that is looked up once more under the exclusive lock, where nothing is evicted until
// its corners are read: so a capped cache answers exactly as an uncapped one.
constexpr int kLookupRounds = 12;

std::uint64_t nanosSince(std::chrono::steady_clock::time_point since) {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - since).count());
}

void atomicMax(std::atomic<double>& a, double v) {
  double cur = a.load(std::memory_order_relaxed);
  while (v > cur && !a.compare_exchange_weak(cur, v, std::memory_order_relaxed)) {
  }
}
void atomicAdd(std::atomic<double>& a, double v) {
  double cur = a.load(std::memory_order_relaxed);
  while (!a.compare_exchange_weak(cur, cur + v, std::memory_order_relaxed)) {
  }
}

VoxelLattice latticeFor(const ProxyField& exact, double h) {
  VoxelLattice lattice;
  lattice.h = h;
  lattice.invH = 1.0 / h;
  // The proxy's centre at voxel (2048,2048,2048), the middle of one of OpenVDB's root
  // children (4096^3 voxels): a proxy centred on the world origin would otherwise straddle
  // eight of them, about 2 MB of internal nodes (measured) before the first leaf.
  lattice.originWorld = exact.meshDistance().bounds().center() - Vec3::Constant(2048.0 * h);
  return lattice;
}

}  // namespace

double FieldCacheStats::hitRate() const {
  const double total = double(hits) + double(misses) + double(exactFallbacks) + double(featureFallbacks);
  return total > 0.0 ? double(hits) / total : 0.0;
}

FieldCache::Impl::Impl(const ProxyField& exactField, const FieldCacheOptions& opts, const VoxelLattice& lat)
    : exact(exactField),
      options(opts),
      lattice(lat),
      fixed{lat.h / 65536.0},
      capLeaves(leavesUnderCap(opts) - poolLeavesFor(opts)),
      leaves(poolLeavesFor(opts)),
      band(lat, opts.bandHalfWidthVoxels),
      sculpts(exactField, lat, FixedPoint{lat.h / 65536.0}, opts.minGridSculptRadiusVoxels) {}

std::size_t FieldCache::Impl::leavesUnderCap(const FieldCacheOptions& opts) {
  return std::max<std::size_t>(1, opts.memoryCapBytes / LeafStore::bytesPerLeaf());
}

std::size_t FieldCache::Impl::poolLeavesFor(const FieldCacheOptions& opts) {
  // Up to 256 leaves (2.7 MB) made ahead, an eighth of the cap at most; they count in it.
  return std::min<std::size_t>(256, leavesUnderCap(opts) / 8);
}

void FieldCache::Impl::ensureFresh() {
  if (!sculpts.stale()) return;
  std::unique_lock<ShardedSharedMutex> lock(mutex);
  if (!sculpts.stale()) return;
  const auto start = std::chrono::steady_clock::now();
  const SculptSyncReport report = sculpts.sync(leaves);
  for (const Aabb& box : report.changedSupportsWorld) band.forgetNear(box);
  kernelsApplied.fetch_add(report.kernelsApplied, std::memory_order_relaxed);
  voxelsUpdated.fetch_add(report.voxelsUpdated, std::memory_order_relaxed);
  atomicAdd(sculptSeconds, double(nanosSince(start)) * 1e-9);
}

Vec3 FieldCache::Impl::voxelCentreWorld(const CacheLeaf& leaf, int offset) const {
  return lattice.voxelWorld(leaf.origin[0] + (offset >> 6), leaf.origin[1] + ((offset >> 3) & 7),
                            leaf.origin[2] + (offset & 7));
}

void FieldCache::Impl::writeVoxel(CacheLeaf& leaf, int offset, const FieldSample& proxy) const {
  VoxelSample s{fixed.value(proxy.value),
                {FixedPoint::gradient(proxy.gradient.x()), FixedPoint::gradient(proxy.gradient.y()),
                 FixedPoint::gradient(proxy.gradient.z())}};
  sculpts.subtractGridKernels(voxelCentreWorld(leaf, offset), leaf, s);
  leaf.voxels[offset] = s;
  leaf.proxyNormals[offset] = packUnitVector(proxy.gradient);
  leaf.filled[offset >> 6].fetch_or(std::uint64_t(1) << (offset & 63), std::memory_order_release);
}

bool FieldCache::Impl::storeProxySamples(std::uint64_t key, const FieldSample* proxy) {
  ShardedSharedLock lock(mutex);
  CacheLeaf* leaf = leaves.find(key);
  if (!leaf || sculpts.stale()) return false;
  std::uint64_t stored = 0;
  for (int offset = 0; offset < kLeafVoxels; ++offset) {
    const int word = offset >> 6;
    const std::uint64_t bit = std::uint64_t(1) << (offset & 63);
    if (leaf->claimed[word].fetch_or(bit, std::memory_order_acq_rel) & bit) continue;  // filled, or being filled
    writeVoxel(*leaf, offset, proxy[offset]);
    ++stored;
  }
  counters[lock.shard()].voxels.fetch_add(stored, std::memory_order_relaxed);
  return true;
}

void FieldCache::Impl::fillVoxel(CacheLeaf& leaf, int offset, FieldQueryHint* hint) const {
  const int word = offset >> 6;
  const std::uint64_t bit = std::uint64_t(1) << (offset & 63);
  if (leaf.claimed[word].fetch_or(bit, std::memory_order_acq_rel) & bit) {
    // Another thread is filling it: the same integers, so wait for them.
    while (!(leaf.filled[word].load(std::memory_order_acquire) & bit)) std::this_thread::yield();
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  writeVoxel(leaf, offset, exact.sampleProxy(voxelCentreWorld(leaf, offset), hint));
  ShardCounters& n = counters[shardOf()];
  n.voxels.fetch_add(1, std::memory_order_relaxed);
  n.fillNanos.fetch_add(nanosSince(start), std::memory_order_relaxed);
}

CellLookup FieldCache::Impl::lookupCell(const Cell& c, bool forQuery, CellCorners& out, FieldQueryHint* hint,
                                        std::uint64_t& missingKey, bool& missingForQuery) const {
  const std::uint64_t key0 = leafKeyOfVoxel(c.i[0], c.i[1], c.i[2]);
  CacheLeaf* leaf0 = leaves.find(key0);
  if (!leaf0) {
    if (forQuery && (band.leafOutside(key0) || band.blockOutside(blockKeyOfVoxel(c.i[0], c.i[1], c.i[2]))))
      return CellLookup::Outside;
    missingKey = key0;
    missingForQuery = forQuery;
    return CellLookup::MissingLeaf;
  }
  out.leaf = leaf0;
  const int offset0 = voxelOffsetInLeaf(c.i[0], c.i[1], c.i[2]);
  const bool interior = (c.i[0] & 7) != 7 && (c.i[1] & 7) != 7 && (c.i[2] & 7) != 7;
  // Below half the cap nothing is near eviction, so reads leave the LRU stamps (set when
  // leaves are allocated) alone: a warm hit then reads the leaf's first cache line only.
  const bool stampReads = 2 * leaves.size() >= capLeaves;
  const std::uint32_t now = tick.load(std::memory_order_relaxed);
  const auto stamp = [now, stampReads](CacheLeaf& leaf) {
    if (stampReads && leaf.lastUse.load(std::memory_order_relaxed) != now)
      leaf.lastUse.store(now, std::memory_order_relaxed);
  };
  // A ready cell lies in a leaf inside a band (forgetBand clears both together), so its
  // band need not be read.
  if (interior && leaf0->ready(offset0)) {
    stamp(*leaf0);
    const VoxelSample* v = leaf0->voxels + offset0;
    out.corner[0] = v, out.corner[1] = v + 1, out.corner[2] = v + 8, out.corner[3] = v + 9;
    out.corner[4] = v + 64, out.corner[5] = v + 65, out.corner[6] = v + 72, out.corner[7] = v + 73;
    return CellLookup::Hit;
  }
  if (forQuery) {
    const std::uint8_t b = leaf0->band.load(std::memory_order_acquire);
    if (b == CacheLeaf::kOutside) return CellLookup::Outside;
    if (b == CacheLeaf::kUndecided) {  // allocated for its neighbours' corners: decide it first
      missingKey = key0;
      missingForQuery = true;
      return CellLookup::MissingLeaf;
    }
  }
  CacheLeaf* cornerLeaf[8];
  int cornerOffset[8];
  for (int n = 0; n < 8; ++n) {
    const int x = c.i[0] + (n >> 2), y = c.i[1] + ((n >> 1) & 1), z = c.i[2] + (n & 1);
    CacheLeaf* leaf = leaf0;
    if (!interior) {
      const std::uint64_t key = leafKeyOfVoxel(x, y, z);
      if (key != key0 && !(leaf = leaves.find(key))) {
        missingKey = key;
        missingForQuery = false;  // a corner of a served cell: allocated whatever its band
        return CellLookup::MissingLeaf;
      }
    }
    cornerLeaf[n] = leaf;
    cornerOffset[n] = voxelOffsetInLeaf(x, y, z);
  }
  for (int n = 0; n < 8; ++n) {
    if (!CacheLeaf::bit(cornerLeaf[n]->filled, cornerOffset[n])) {
      fillVoxel(*cornerLeaf[n], cornerOffset[n], hint);
      out.filledAny = true;
    }
    out.corner[n] = &cornerLeaf[n]->voxels[cornerOffset[n]];
    stamp(*cornerLeaf[n]);
  }
  const bool inside = leaf0->band.load(std::memory_order_acquire) == CacheLeaf::kInside;
  if (!options.exactAtFeatures) {
    if (inside) leaf0->setReady(offset0);
    return CellLookup::Hit;
  }
  if (!CacheLeaf::bit(leaf0->tested, offset0)) {
    std::uint32_t normals[8];
    for (int n = 0; n < 8; ++n) normals[n] = cornerLeaf[n]->proxyNormals[cornerOffset[n]];
    bool smooth = cellIsSmooth(normals, options.toleranceVoxels);
    if (!smooth) {
      // The corners' gradients turn: smooth curvature or a crease. One exact sample at the
      // cell centre tells them apart: the interpolant's error there.
      const double half[3] = {0.5, 0.5, 0.5};
      const Vec3 centre = lattice.voxelWorld(c.i[0], c.i[1], c.i[2]) + Vec3::Constant(0.5 * lattice.h);
      VoxelSample sculpt{0, {0, 0, 0}};
      sculpts.subtractGridKernels(centre, *leaf0, sculpt);
      const double exactValue = exact.sampleProxy(centre, hint).value + sculpt.value * fixed.valueQuantum;
      smooth = std::abs(interpolateCell(out.corner, half, lattice.h, fixed).value - exactValue) <=
               options.toleranceVoxels * lattice.h;
    }
    if (smooth) CacheLeaf::setBit(leaf0->smooth, offset0);
    CacheLeaf::setBit(leaf0->tested, offset0);
  }
  if (!CacheLeaf::bit(leaf0->smooth, offset0)) return CellLookup::Feature;
  if (inside) leaf0->setReady(offset0);
  return CellLookup::Hit;
}

FieldSample FieldCache::Impl::interpolate(const CellCorners& cell, const double t[3], const Vec3& p) const {
  FieldSample s = interpolateCell(cell.corner, t, lattice.h, fixed);
  if (cell.leaf->narrowLipschitz > 0.0) {
    const SculptEvaluation e = sculpts.evaluateNarrow(p);
    s.value -= e.value;
    s.gradient -= e.gradient;
  }
  return s;
}

void FieldCache::Impl::ensureLeaf(std::uint64_t key, bool forQuery) {
  bool outside = false;
  std::uint64_t generation = 0;
  bool blockKnown = true, blockOutside = false;
  const std::uint64_t block = blockOfLeaf(key);
  if (forQuery) {
    // The decisions take an exact proxy sample each, under the shared lock only.
    ShardedSharedLock lock(mutex);
    if (leafDecided(key)) return;
    generation = levelsGeneration;
    blockKnown = band.blockDecided(block);
    blockOutside = blockKnown ? band.blockOutside(block) : band.blockIsOutside(exact, sculpts, block, levels);
    outside = blockOutside || band.leafIsOutside(exact, sculpts, key, levels);
  }
  std::unique_lock<ShardedSharedMutex> lock(mutex);
  if (forQuery) {
    if (generation != levelsGeneration || sculpts.stale()) return;  // decided for another field: ask again
    if (!blockKnown) band.decideBlock(block, blockOutside);
  }
  placeLeaf(key, forQuery, outside, true);
}

void FieldCache::Impl::ensureLeafLocked(std::uint64_t key, bool forQuery) {
  bool outside = false;
  if (forQuery) {
    if (leafDecided(key)) return;
    const std::uint64_t block = blockOfLeaf(key);
    if (!band.blockDecided(block)) band.decideBlock(block, band.blockIsOutside(exact, sculpts, block, levels));
    outside = band.blockOutside(block) || band.leafIsOutside(exact, sculpts, key, levels);
  }
  placeLeaf(key, forQuery, outside, false);
}

std::uint64_t FieldCache::Impl::blockOfLeaf(std::uint64_t key) {
  return blockKeyOfVoxel(unpackKeyAxis(key, 0) * kLeafDim, unpackKeyAxis(key, 1) * kLeafDim,
                         unpackKeyAxis(key, 2) * kLeafDim);
}

bool FieldCache::Impl::leafDecided(std::uint64_t key) const {
  const CacheLeaf* leaf = leaves.find(key);
  return leaf ? leaf->band.load(std::memory_order_acquire) != CacheLeaf::kUndecided
              : band.leafOutside(key) || band.blockOutside(blockOfLeaf(key));
}

void FieldCache::Impl::placeLeaf(std::uint64_t key, bool forQuery, bool outside, bool evict) {
  CacheLeaf* leaf = leaves.find(key);
  if (!leaf) {
    if (forQuery && outside) {
      band.rejectLeaf(key);
      rejected.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    leaf = leaves.insert(key);
    sculpts.refreshLeaf(*leaf);
    const std::uint32_t now = tick.fetch_add(1, std::memory_order_relaxed) + 1;
    leaf->lastUse.store(now, std::memory_order_relaxed);
    allocated.fetch_add(1, std::memory_order_relaxed);
    if (evict) evictOverCap(now);
  }
  if (forQuery) leaf->band.store(outside ? CacheLeaf::kOutside : CacheLeaf::kInside, std::memory_order_release);
}

void FieldCache::Impl::evictOverCap(std::uint32_t protectedStamp) {
  if (leaves.size() > capLeaves)
    evicted.fetch_add(leaves.evictTo(capLeaves - capLeaves / 8, protectedStamp), std::memory_order_relaxed);
}

FieldSample FieldCache::Impl::sampleExclusively(const Cell& cell, const Vec3& p, FieldQueryHint* hint) {
  // Leaves are stamped from 1 on; once the corners are read no leaf needs sparing.
  constexpr std::uint32_t kNoStamp = 0;
  std::unique_lock<ShardedSharedMutex> lock(mutex);
  ShardCounters& n = counters[shardOf()];
  // Each round allocates a leaf or decides one: a cell's corners lie in at most eight.
  for (int round = 0; round < 2 * 8 + 1 && !sculpts.stale(); ++round) {
    std::uint64_t missing = 0;
    bool missingForQuery = false;
    CellCorners corners;
    const CellLookup found = lookupCell(cell, true, corners, hint, missing, missingForQuery);
    if (found == CellLookup::Hit) {
      (corners.filledAny ? n.misses : n.hits).fetch_add(1, std::memory_order_relaxed);
      const FieldSample s = interpolate(corners, cell.t, p);
      evictOverCap(kNoStamp);
      return s;
    }
    if (found != CellLookup::MissingLeaf) {
      (found == CellLookup::Feature ? n.features : n.fallbacks).fetch_add(1, std::memory_order_relaxed);
      evictOverCap(kNoStamp);
      lock.unlock();
      return exact.sample(p, hint);
    }
    ensureLeafLocked(missing, missingForQuery);
  }
  n.fallbacks.fetch_add(1, std::memory_order_relaxed);  // the sculpts changed meanwhile
  evictOverCap(kNoStamp);
  lock.unlock();
  return exact.sample(p, hint);
}

FieldCache::FieldCache(const ProxyField& exact, FieldCacheOptions options) : exact_(exact), options_(options) {
  const double diagonal = exact_.meshDistance().bounds().diagonal();
  if (std::isnan(options_.voxelSize) || std::isinf(options_.voxelSize))
    throw ArgumentError("FieldCache", "voxel size must be finite, got " + std::to_string(options_.voxelSize));
  voxelSize_ = options_.voxelSize > 0.0 ? options_.voxelSize : diagonal / 256.0;
  if (!(voxelSize_ > 0.0)) throw ArgumentError("FieldCache", "the proxy has zero extent: cannot derive a voxel size");
  if (diagonal / voxelSize_ > double(1 << 20))
    throw ArgumentError("FieldCache", "voxel size " + std::to_string(voxelSize_) +
                                          " is too small for the proxy (more than 2^20 voxels across)");
  if (!(options_.bandHalfWidthVoxels > 0.0) || !std::isfinite(options_.bandHalfWidthVoxels))
    throw ArgumentError("FieldCache", "band half-width must be a positive number of voxels");
  if (!(options_.toleranceVoxels > 0.0) || !std::isfinite(options_.toleranceVoxels))
    throw ArgumentError("FieldCache", "tolerance must be a positive number of voxels");
  if (!(options_.minGridSculptRadiusVoxels >= 0.0) || !std::isfinite(options_.minGridSculptRadiusVoxels))
    throw ArgumentError("FieldCache", "the smallest grid sculpt radius must be a finite number of voxels >= 0");
  if (options_.memoryCapBytes < LeafStore::bytesPerLeaf())
    throw ArgumentError("FieldCache", "memory cap must hold at least one leaf (" +
                                          std::to_string(LeafStore::bytesPerLeaf()) + " bytes)");
  options_.voxelSize = voxelSize_;
  impl_ = std::make_unique<Impl>(exact_, options_, latticeFor(exact_, voxelSize_));
}

FieldCache::~FieldCache() = default;

Aabb FieldCache::bounds() const { return exact_.bounds(); }
Vec3 FieldCache::voxelOriginWorld() const { return impl_->lattice.originWorld; }

FieldSample FieldCache::sample(const Vec3& p, FieldQueryHint* hint) const {
  Impl& m = *impl_;
  m.ensureFresh();
  Cell cell;
  if (m.lattice.locate(p, cell)) {
    bool outside = false;
    for (int round = 0; round < kLookupRounds && !outside; ++round) {
      std::uint64_t missing = 0;
      bool missingForQuery = false;
      CellCorners corners;
      {
        ShardedSharedLock lock(m.mutex);
        const CellLookup found = m.lookupCell(cell, true, corners, hint, missing, missingForQuery);
        Impl::ShardCounters& n = m.counters[lock.shard()];
        if (found == CellLookup::Hit) {
          (corners.filledAny ? n.misses : n.hits).fetch_add(1, std::memory_order_relaxed);
          return m.interpolate(corners, cell.t, p);
        }
        if (found == CellLookup::Feature) {
          n.features.fetch_add(1, std::memory_order_relaxed);
          return exact_.sample(p, hint);
        }
        outside = found == CellLookup::Outside;
      }
      if (!outside) m.ensureLeaf(missing, missingForQuery);
    }
    if (!outside) return m.sampleExclusively(cell, p, hint);
  }
  m.counters[m.shardOf()].fallbacks.fetch_add(1, std::memory_order_relaxed);
  return exact_.sample(p, hint);
}

bool FieldCache::Impl::cellFilled(const Cell& c) const {
  const CacheLeaf* leaf = nullptr;
  std::uint64_t key = ~std::uint64_t(0);
  for (int n = 0; n < 8; ++n) {
    const int x = c.i[0] + (n >> 2), y = c.i[1] + ((n >> 1) & 1), z = c.i[2] + (n & 1);
    const std::uint64_t k = leafKeyOfVoxel(x, y, z);
    if (k != key) leaf = leaves.find(key = k);
    if (!leaf || !CacheLeaf::bit(leaf->filled, voxelOffsetInLeaf(x, y, z))) return false;
  }
  return true;
}

bool FieldCache::isCached(const Vec3& p) const {
  Impl& m = *impl_;
  m.ensureFresh();
  Cell c;
  if (!m.lattice.locate(p, c)) return false;
  ShardedSharedLock lock(m.mutex);
  if (!m.cellFilled(c)) return false;
  if (!m.options.exactAtFeatures) return true;
  const CacheLeaf* leaf0 = m.leaves.find(leafKeyOfVoxel(c.i[0], c.i[1], c.i[2]));
  const int o = voxelOffsetInLeaf(c.i[0], c.i[1], c.i[2]);
  return !CacheLeaf::bit(leaf0->tested, o) || CacheLeaf::bit(leaf0->smooth, o);
}

double FieldCache::levelDistanceBound(const Vec3& p, double level, const FieldSample& s) const {
  Impl& m = *impl_;
  Cell c;
  if (m.lattice.locate(p, c)) {
    ShardedSharedLock lock(m.mutex);
    CellCorners corners;
    std::uint64_t missing = 0;
    bool missingForQuery = false;
    if (m.lookupCell(c, true, corners, nullptr, missing, missingForQuery) == CellLookup::Hit) {
      // The interpolant's slope bound holds within the cell: the step stays in it (a
      // thousandth of a voxel past a face, so that a ray on one moves on).
      const double lipschitz = cellLipschitz(corners.corner, m.lattice.h, m.fixed) + corners.leaf->narrowLipschitz;
      double wall = 1.0;
      for (int k = 0; k < 3; ++k) wall = std::min({wall, c.t[k], 1.0 - c.t[k]});
      const double step = std::max(wall, 1e-3) * m.lattice.h;
      return lipschitz > 0.0 ? std::min(std::abs(s.value - level) / lipschitz, step) : step;
    }
  }
  // Everywhere else the exact field serves the query: its own eq. 9.
  return exact_.levelDistanceBound(p, level, s);
}

void FieldCache::setActiveLevels(std::vector<double> levels) {
  for (const double l : levels)
    if (!std::isfinite(l)) throw ArgumentError("FieldCache::setActiveLevels", "levels must be finite");
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  Impl& m = *impl_;
  std::unique_lock<ShardedSharedMutex> lock(m.mutex);
  // Painting adds a level per stroke (jittered levels): most fall between levels in use,
  // where no band decision changes, and adding levels never moves a leaf out of a band.
  // Filled voxels stay valid in every case.
  const bool added = std::includes(levels.begin(), levels.end(), m.levels.begin(), m.levels.end());
  if (added && m.band.decisionsHoldWhenAdding(m.levels, levels)) {
    m.levels = std::move(levels);
    return;
  }
  m.levels = std::move(levels);
  ++m.levelsGeneration;
  if (m.prefill) m.prefill->levelsChanged();
  if (added) {
    m.band.forgetOutside();
    m.leaves.forEach([](std::uint64_t, CacheLeaf& leaf) {
      if (leaf.band.load(std::memory_order_relaxed) == CacheLeaf::kOutside) leaf.forgetBand();
    });
    return;
  }
  m.band.clear();
  m.leaves.forEach([](std::uint64_t, CacheLeaf& leaf) { leaf.forgetBand(); });
}

std::vector<double> FieldCache::activeLevels() const {
  ShardedSharedLock lock(impl_->mutex);
  return impl_->levels;
}

std::vector<double> FieldCache::crossCheck(const std::vector<Vec3>& points) const {
  Impl& m = *impl_;
  std::vector<FieldSample> cached;
  sampleBatch(points, cached);
  std::vector<double> error(points.size(), 0.0);
  tbb::parallel_for(std::size_t(0), points.size(), [&](std::size_t i) {
    error[i] = std::abs(cached[i].value - exact_.sample(points[i]).value) * m.lattice.invH;
  });
  double worst = 0.0;
  for (const double e : error) worst = std::max(worst, e);
  atomicMax(m.maxErrorVoxels, worst);
  m.crossChecked.fetch_add(points.size(), std::memory_order_relaxed);
  return error;
}

std::size_t FieldCache::fillBands(const std::vector<Vec3>& seeds, Interrupter* interrupter) {
  Impl& m = *impl_;
  const InterruptScope interrupt(interrupter, "filling the band");
  m.ensureFresh();
  std::unordered_set<std::uint64_t> visited;
  std::vector<std::uint64_t> frontier;
  for (const Vec3& p : seeds) {
    Cell c;
    if (!m.lattice.locate(p, c)) continue;
    const std::uint64_t key = leafKeyOfVoxel(c.i[0], c.i[1], c.i[2]);
    if (visited.insert(key).second) frontier.push_back(key);
  }
  std::size_t total = 0;
  while (!frontier.empty()) {
    // Decide and allocate the wave's leaves, then fill all their voxels (and the corners
    // their cells need from the next leaves), one leaf per task.
    tbb::this_task_arena::isolate([&] {
      tbb::parallel_for(std::size_t(0), frontier.size(), [&](std::size_t i) { m.ensureLeaf(frontier[i], true); });
    });
    std::vector<std::uint64_t> kept;
    {
      ShardedSharedLock lock(m.mutex);
      for (const std::uint64_t key : frontier)
        if (const CacheLeaf* leaf = m.leaves.find(key); leaf && leaf->band.load() == CacheLeaf::kInside) kept.push_back(key);
    }
    tbb::this_task_arena::isolate([&] {
      tbb::parallel_for(std::size_t(0), kept.size(), [&](std::size_t i) {
        const int ox = unpackKeyAxis(kept[i], 0) * kLeafDim, oy = unpackKeyAxis(kept[i], 1) * kLeafDim,
                  oz = unpackKeyAxis(kept[i], 2) * kLeafDim;
        FieldQueryHint hint;
        for (int x = 0; x < kLeafDim; ++x)
          for (int y = 0; y < kLeafDim; ++y)
            for (int step = 0; step < kLeafDim; ++step) {
              const int z = (y & 1) ? kLeafDim - 1 - step : step;  // serpentine: each query near the last
              Cell c{{ox + x, oy + y, oz + z}, {0.0, 0.0, 0.0}};
              for (int round = 0; round < kLookupRounds; ++round) {
                std::uint64_t missing = 0;
                bool missingForQuery = false;
                CellCorners corners;
                CellLookup found;
                {
                  ShardedSharedLock lock(m.mutex);
                  found = m.lookupCell(c, false, corners, &hint, missing, missingForQuery);
                }
                if (found != CellLookup::MissingLeaf) break;
                m.ensureLeaf(missing, false);
              }
            }
      });
    });
    total += kept.size();
    interrupt.check();
    std::vector<std::uint64_t> next;
    {
      ShardedSharedLock lock(m.mutex);
      if (m.leaves.size() >= m.capLeaves) break;
      for (const std::uint64_t key : kept) {
        const int x = unpackKeyAxis(key, 0), y = unpackKeyAxis(key, 1), z = unpackKeyAxis(key, 2);
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
              const std::uint64_t nk = packKey(x + dx, y + dy, z + dz);
              if (visited.insert(nk).second) next.push_back(nk);
            }
      }
    }
    frontier = std::move(next);
  }
  return total;
}

void FieldCache::startPrefill() {
  if (!impl_->prefill) impl_->prefill = std::make_unique<BandPrefill>(*impl_);
}

FieldCache::PrefillPause::PrefillPause(const FieldCache& cache) : prefill_(cache.impl_->prefill.get()) {
  if (prefill_) prefill_->pause();
}
FieldCache::PrefillPause::~PrefillPause() {
  if (prefill_) prefill_->resume();
}

std::vector<CachedLeaf> FieldCache::residentLeaves(bool withValues) const {
  Impl& m = *impl_;
  m.ensureFresh();
  ShardedSharedLock lock(m.mutex);
  std::vector<CachedLeaf> out;
  out.reserve(m.leaves.size());
  m.leaves.forEach([&](std::uint64_t, CacheLeaf& leaf) {
    CachedLeaf c;
    c.originIndex = {leaf.origin[0], leaf.origin[1], leaf.origin[2]};
    c.voxelCentresWorld.extend(m.lattice.voxelWorld(leaf.origin[0], leaf.origin[1], leaf.origin[2]));
    c.voxelCentresWorld.extend(m.lattice.voxelWorld(leaf.origin[0] + 7, leaf.origin[1] + 7, leaf.origin[2] + 7));
    c.serial = leaf.serial;
    c.filledVoxels = leaf.filledCount();
    if (withValues) {
      c.values.assign(kLeafVoxels, std::numeric_limits<float>::quiet_NaN());
      for (int o = 0; o < kLeafVoxels; ++o)
        if (CacheLeaf::bit(leaf.filled, o)) c.values[o] = static_cast<float>(leaf.voxels[o].value * m.fixed.valueQuantum);
    }
    out.push_back(std::move(c));
  });
  return out;
}

FieldCacheStats FieldCache::stats() const {
  const Impl& m = *impl_;
  FieldCacheStats s;
  std::uint64_t fillNanos = 0;
  for (const Impl::ShardCounters& n : m.counters) {
    s.hits += n.hits.load();
    s.misses += n.misses.load();
    s.exactFallbacks += n.fallbacks.load();
    s.featureFallbacks += n.features.load();
    s.voxelsFilled += n.voxels.load();
    s.traces += n.traces.load();
    s.traceCells += n.traceCells.load();
    fillNanos += n.fillNanos.load();
  }
  s.fillSeconds = double(fillNanos) * 1e-9;
  s.leavesAllocated = m.allocated.load();
  s.leavesEvicted = m.evicted.load();
  s.leavesRejected = m.rejected.load();
  s.sculptKernelsApplied = m.kernelsApplied.load();
  s.sculptVoxelsUpdated = m.voxelsUpdated.load();
  s.sculptUpdateSeconds = m.sculptSeconds.load();
  s.maxErrorVoxels = m.maxErrorVoxels.load();
  if (m.prefill) {
    s.prefillLeaves = m.prefill->leavesFilled();
    s.prefillSeconds = m.prefill->seconds();
    s.prefillRunning = !m.prefill->idle();
  }
  s.crossChecked = m.crossChecked.load();
  ShardedSharedLock lock(m.mutex);
  s.leavesResident = m.leaves.size();
  s.leafBytes = m.leaves.size() * LeafStore::bytesPerLeaf();
  s.bytes = m.leaves.memoryBytes() + m.band.memoryBytes();
  s.gridSculpts = m.sculpts.gridKernels();
  s.exactSculpts = m.sculpts.narrowKernels();
  return s;
}

}  // namespace overcoat
