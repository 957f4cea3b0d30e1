#include "cache/field_cache.h"

#include <openvdb/openvdb.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <mutex>
#include <unordered_map>
#include <unordered_set>

#include "cache/leaf_table.h"
#include "cache/sharded_shared_mutex.h"
#include "field/sculpt_index.h"
#include "util/error.h"

namespace overcoat {
namespace {

using Tree = openvdb::FloatTree;
using Leaf = Tree::LeafNodeType;

constexpr int kLeafLog2 = 3;   // 8^3 voxels per leaf
constexpr int kBlockLog2 = 7;  // 128^3 voxels: the span of OpenVDB's lowest internal node
constexpr double kSqrt3 = 1.7320508075688772;
// Voxel indices are kept within +-2^22 so that leaf keys (21 bits per axis) never wrap.
constexpr double kMaxIndex = static_cast<double>(1 << 22);
constexpr std::size_t kChunkPoints = std::size_t(1) << 14;  // sampleBatch bounds its protected leaves
constexpr int kFillRounds = 3;  // then a point whose leaves keep vanishing goes to the exact field

// A leaf or block key: its origin shifted right by log2 of its size, 21 bits per axis.
std::uint64_t packKey(int x, int y, int z) {
  constexpr std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
  return ((std::uint64_t(x) & mask) << 42) | ((std::uint64_t(y) & mask) << 21) | (std::uint64_t(z) & mask);
}
int unpackAxis(std::uint64_t key, int shift) {
  const std::int64_t v = static_cast<std::int64_t>((key >> shift) & ((std::uint64_t(1) << 21) - 1));
  return static_cast<int>(v >= (std::int64_t(1) << 20) ? v - (std::int64_t(1) << 21) : v);
}
openvdb::Coord keyOrigin(std::uint64_t key, int log2) {
  return openvdb::Coord(unpackAxis(key, 42) * (1 << log2), unpackAxis(key, 21) * (1 << log2),
                        unpackAxis(key, 0) * (1 << log2));
}
std::uint64_t leafKeyOfVoxel(int x, int y, int z) { return packKey(x >> kLeafLog2, y >> kLeafLog2, z >> kLeafLog2); }
std::uint64_t blockKeyOfLeafKey(std::uint64_t leafKey) {
  constexpr int s = kBlockLog2 - kLeafLog2;
  return packKey(unpackAxis(leafKey, 42) >> s, unpackAxis(leafKey, 21) >> s, unpackAxis(leafKey, 0) >> s);
}

// The trilinear cell holding a point: lower corner voxel and the fractions along each axis.
struct Cell {
  int i[3];
  double t[3];
};

bool locateCell(const Vec3& p, const Vec3& origin, double invH, Cell& c) {
  for (int k = 0; k < 3; ++k) {
    const double u = (p[k] - origin[k]) * invH;
    if (!(std::abs(u) < kMaxIndex)) return false;  // also rejects NaN
    const double f = std::floor(u);
    c.i[k] = static_cast<int>(f);
    c.t[k] = u - f;
  }
  return true;
}

// The distinct leaves holding the cell's eight corners (1, 2, 4 or 8).
int cornerLeafKeys(const Cell& c, std::uint64_t keys[8]) {
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = c.i[k] >> kLeafLog2;
    hi[k] = (c.i[k] + 1) >> kLeafLog2;
  }
  int n = 0;
  for (int x = lo[0]; x <= hi[0]; ++x)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int z = lo[2]; z <= hi[2]; ++z) keys[n++] = packKey(x, y, z);
  return n;
}

// Trilinear value at fractions t of corners v[dx*4 + dy*2 + dz], and the exact gradient of
// that interpolant (so the optimizer sees a consistent pair), world units via invH.
FieldSample trilinear(const float v[8], const double t[3], double invH) {
  const double tx = t[0], ty = t[1], tz = t[2];
  const double d00 = double(v[1]) - v[0], d01 = double(v[3]) - v[2];  // along z at (x0,y0), (x0,y1)
  const double d10 = double(v[5]) - v[4], d11 = double(v[7]) - v[6];  // at (x1,y0), (x1,y1)
  const double c00 = v[0] + tz * d00, c01 = v[2] + tz * d01;
  const double c10 = v[4] + tz * d10, c11 = v[6] + tz * d11;
  const double c0 = c00 + ty * (c01 - c00), c1 = c10 + ty * (c11 - c10);
  const double dz0 = d00 + ty * (d01 - d00), dz1 = d10 + ty * (d11 - d10);
  FieldSample s;
  s.value = c0 + tx * (c1 - c0);
  s.gradient = Vec3((c1 - c0) * invH, ((1.0 - tx) * (c01 - c00) + tx * (c11 - c10)) * invH,
                    (dz0 + tx * (dz1 - dz0)) * invH);
  return s;
}

// Does trilinear interpolation stay within `limit` (field units) of the field in the cell
// whose lower corner is apron sample (i,j,k) of a 9^3 apron (voxel size h)? Estimated from
// the corners' exact values and gradients: each corner's first-order prediction of the cell
// centre against the interpolated centre value. Planar pieces give 0. For a smooth field
// the estimate is twice the interpolation error at the centre (the quadratic term enters
// both with the same sign), for a kink (sharp proxy edges, the medial axis) two to five
// times the largest error in the cell; hence the comparison with 2 x limit. A heuristic: a
// feature smaller than a voxel that all eight corners miss goes unseen.
bool cellIsLinear(const FieldSample* apron, int i, int j, int k, double h, double limit) {
  const FieldSample* c[8];
  double mean = 0.0;
  for (int n = 0; n < 8; ++n) {
    c[n] = &apron[((i + (n >> 2)) * 9 + j + ((n >> 1) & 1)) * 9 + k + (n & 1)];
    mean += c[n]->value;
  }
  mean *= 0.125;
  for (int n = 0; n < 8; ++n) {
    const Vec3 toCentre = h * Vec3(0.5 - (n >> 2), 0.5 - ((n >> 1) & 1), 0.5 - (n & 1));
    if (std::abs(c[n]->value + c[n]->gradient.dot(toCentre) - mean) > 2.0 * limit) return false;
  }
  return true;
}

// Bookkeeping of one filled leaf; the leaf table holds its slot number.
struct LeafRecord {
  openvdb::Coord origin;
  double centreValue = 0.0;   // exact field at the leaf centre: re-tests bands without a query
  std::uint64_t fillSerial = 0;
  mutable std::atomic<std::uint32_t> lastUse{0};  // LRU stamp, written by readers under the shared lock
  bool live = false;
};

// Hit: interpolate. Feature: in the band, but a cell the fill judged non-linear (exact).
enum class CellStatus { Hit, Feature, Missing, Outside };

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void atomicMax(std::atomic<double>& a, double v) {
  double cur = a.load(std::memory_order_relaxed);
  while (v > cur && !a.compare_exchange_weak(cur, v, std::memory_order_relaxed)) {
  }
}

}  // namespace

double FieldCacheStats::hitRate() const {
  const double total = double(hits) + double(misses) + double(exactFallbacks) + double(featureFallbacks);
  return total > 0.0 ? double(hits) / total : 0.0;
}

struct FieldCache::Impl {
  double h = 1.0, invH = 1.0;
  Vec3 origin = Vec3::Zero();  // world position of voxel (0,0,0)
  double reachLeaf = 0.0, reachBlock = 0.0;  // world units, see nearAnyLevel
  std::size_t bytesPerLeaf = 0;
  openvdb::FloatGrid::Ptr grid;

  // Guards everything below it except the atomics. Readers hold their shard of it while
  // they read leaves; structure changes hold it exclusively; TBB never runs while it is held.
  mutable ShardedSharedMutex mutex;
  std::vector<double> levels{0.0};
  std::uint64_t generation = 0;  // bumped when levels or the field change: stale fills are dropped
  std::deque<LeafRecord> records;
  std::vector<std::uint32_t> freeSlots;
  std::size_t liveLeaves = 0;
  std::uint64_t nextSerial = 1;
  std::unordered_set<std::uint64_t> rejectedLeaves;      // leaf keys outside every band
  std::unordered_map<std::uint64_t, bool> blocks;        // block key -> whole block outside every band
  std::vector<SculptStroke> reachSculpts;                // exact strokes grown by sqrt(3) voxels
  SculptIndex reachIndex{1.0};
  LeafTable table;                     // leaf key -> values, for the read path
  std::atomic<std::uint32_t> tick{1};  // LRU clock: advances once per fill round
  std::atomic<bool> trackUse{false};   // stamp reads: the leaves fill half the cap

  // Sample counts, one line per lock shard so that threads do not share them.
  struct alignas(64) ShardCounters {
    std::atomic<std::uint64_t> hits{0}, misses{0}, fallbacks{0}, features{0};
  };
  mutable std::array<ShardCounters, ShardedSharedMutex::kShards> counters;
  std::atomic<std::uint64_t> filled{0}, evicted{0}, invalidated{0}, released{0}, rejected{0}, crossChecked{0};
  std::atomic<double> fillSeconds{0.0}, maxErrorVoxels{0.0};

  const Tree& tree() const { return grid->tree(); }
  Tree& mutableTree() { return grid->tree(); }

  Vec3 leafCentre(const openvdb::Coord& o) const {
    return origin + Vec3(o.x() + 3.5, o.y() + 3.5, o.z() + 3.5) * h;
  }
  Vec3 blockCentre(const openvdb::Coord& o) const {
    return origin + Vec3(o.x() + 63.5, o.y() + 63.5, o.z() + 63.5) * h;
  }
  Vec3 voxelWorld(const openvdb::Coord& o, int i, int j, int k) const {
    return origin + Vec3(double(o.x() + i), double(o.y() + j), double(o.z() + k)) * h;
  }

  // Could a region whose points lie within `reach` of cWorld hold a query point within the
  // band of a level? Conservative: the exact field's eq. 9 bound at the centre is a lower
  // bound on the distance to each level set.
  bool nearAnyLevel(const ProxyField& exact, const Vec3& c, const FieldSample& s, const std::vector<double>& lv,
                    double reach) const {
    for (const double l : lv)
      if (exact.levelDistanceBound(c, l, s) <= reach) return true;
    return false;
  }

  // Reads the cell's eight corner values if their leaves are filled (and stamps those
  // leaves for the LRU once the cache nears its cap). Caller holds the shared lock.
  CellStatus gather(const Cell& c, float v[8]) const {
    const int lx = c.i[0] & 7, ly = c.i[1] & 7, lz = c.i[2] & 7;
    if (lx != 7 && ly != 7 && lz != 7) {
      // All corners in one leaf (343 of 512 cells): read its buffer directly.
      const std::uint64_t key = leafKeyOfVoxel(c.i[0], c.i[1], c.i[2]);
      const LeafTable::Entry* e = table.find(key);
      if (!e) return missingStatus(key);
      stamp(e->slot);
      const int offset = (lx << 6) | (ly << 3) | lz;
      if (!((e->cellMask[offset >> 6] >> (offset & 63)) & 1)) return CellStatus::Feature;
      const float* d = e->values + offset;
      v[0] = d[0], v[1] = d[1], v[2] = d[8], v[3] = d[9];
      v[4] = d[64], v[5] = d[65], v[6] = d[72], v[7] = d[73];
      return CellStatus::Hit;
    }
    // Corners across leaf borders: look each distinct leaf up once.
    const LeafTable::Entry* e = nullptr;
    for (int n = 0; n < 8; ++n) {
      const int x = c.i[0] + (n >> 2), y = c.i[1] + ((n >> 1) & 1), z = c.i[2] + (n & 1);
      const std::uint64_t key = leafKeyOfVoxel(x, y, z);
      if (!e || e->key != key) {
        e = table.find(key);
        if (!e) return missingStatus(key);
        stamp(e->slot);
      }
      const int offset = ((x & 7) << 6) | ((y & 7) << 3) | (z & 7);
      if (n == 0 && !((e->cellMask[offset >> 6] >> (offset & 63)) & 1)) return CellStatus::Feature;
      v[n] = e->values[offset];
    }
    return CellStatus::Hit;
  }

  CellStatus missingStatus(std::uint64_t leafKey) const {
    if (rejectedLeaves.count(leafKey)) return CellStatus::Outside;
    const auto b = blocks.find(blockKeyOfLeafKey(leafKey));
    return b != blocks.end() && b->second ? CellStatus::Outside : CellStatus::Missing;
  }

  // LRU stamps cost a scattered write per sample, so they are kept only once the leaves
  // fill half the cap; until then there is nothing to evict.
  void stamp(std::uint32_t slot) const {
    if (!trackUse.load(std::memory_order_relaxed)) return;
    const std::uint32_t now = tick.load(std::memory_order_relaxed);
    std::atomic<std::uint32_t>& use = records[slot].lastUse;
    if (use.load(std::memory_order_relaxed) != now) use.store(now, std::memory_order_relaxed);
  }

  // Removes a filled leaf. Caller holds the exclusive lock.
  void removeLeaf(std::uint32_t slot) {
    LeafRecord& r = records[slot];
    table.erase(leafKeyOfVoxel(r.origin.x(), r.origin.y(), r.origin.z()));
    delete mutableTree().stealNode<Leaf>(r.origin, 0.0f, false);
    r.live = false;
    freeSlots.push_back(slot);
    --liveLeaves;
  }

  // Evicts least recently used leaves not stamped `now` until the leaves fit 7/8 of the cap
  // (the slack keeps evictions rare). Caller holds the exclusive lock.
  void evictOverCap(std::size_t cap, std::uint32_t now) {
    if (liveLeaves * bytesPerLeaf <= cap) return;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> order;  // (last use, slot)
    for (std::uint32_t s = 0; s < records.size(); ++s) {
      const std::uint32_t use = records[s].lastUse.load(std::memory_order_relaxed);
      if (records[s].live && use != now) order.emplace_back(use, s);
    }
    std::sort(order.begin(), order.end());
    const std::size_t target = cap - cap / 8;
    for (const auto& [use, slot] : order) {
      if (liveLeaves * bytesPerLeaf <= target) break;
      removeLeaf(slot);
      evicted.fetch_add(1, std::memory_order_relaxed);
    }
  }

  // Rebuilds the strokes that levelDistanceBound consults: each support grown by sqrt(3)
  // voxels (the reach of a trilinear cell's corners), amplitude scaled so that the index's
  // Lipschitz term |K'| 3/(2 R') stays the stroke's own |K| 3/(2 R).
  void rebuildReachSculpts(const ProxyField& exact) {
    const double grow = kSqrt3 * h;
    reachSculpts.clear();
    reachIndex = SculptIndex(std::max(exact.meshDistance().bounds().diagonal() / 32.0, 1e-9));
    for (const SculptStroke& s : exact.sculpts()) {
      SculptStroke g = s;
      g.radius = s.radius + grow;
      g.amplitude = s.amplitude * g.radius / s.radius;
      reachIndex.add(static_cast<std::uint32_t>(reachSculpts.size()), g);
      reachSculpts.push_back(std::move(g));
    }
  }
};

FieldCache::FieldCache(const ProxyField& exact, FieldCacheOptions options)
    : exact_(exact), options_(options), impl_(std::make_unique<Impl>()) {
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
  if (options_.memoryCapBytes == 0) throw ArgumentError("FieldCache", "memory cap must be positive");
  options_.voxelSize = voxelSize_;

  Impl& m = *impl_;
  m.h = voxelSize_;
  m.invH = 1.0 / voxelSize_;
  // A query within the band needs corners up to sqrt(3) voxels further; a leaf's voxel
  // centres lie within 3.5 sqrt(3) voxels of its centre, a block's within 63.5 sqrt(3).
  m.reachLeaf = (3.5 * kSqrt3 + options_.bandHalfWidthVoxels + kSqrt3) * m.h;
  m.reachBlock = (63.5 * kSqrt3 + options_.bandHalfWidthVoxels + kSqrt3) * m.h;
  // The proxy's centre at voxel (2048,2048,2048), the middle of one of OpenVDB's root
  // children (4096^3 voxels): a proxy centred on the world origin would otherwise straddle
  // eight of them, about 2 MB of internal nodes (measured) before the first leaf.
  m.origin = exact_.meshDistance().bounds().center() - Vec3::Constant(2048.0 * m.h);
  voxelOriginWorld_ = m.origin;
  m.grid = openvdb::FloatGrid::create(0.0f);
  openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(m.h);
  xform->postTranslate(openvdb::Vec3d(m.origin.x(), m.origin.y(), m.origin.z()));
  m.grid->setTransform(xform);
  m.grid->setName("canvas_field");
  m.bytesPerLeaf = Leaf(openvdb::Coord(0), 0.0f, true).memUsage();
  m.rebuildReachSculpts(exact_);
}

FieldCache::~FieldCache() = default;

Aabb FieldCache::bounds() const { return exact_.bounds(); }

std::size_t FieldCache::ensureLeaves(const std::vector<std::uint64_t>& keys) const {
  Impl& m = *impl_;
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::uint64_t> unknown, newBlocks;
  std::vector<double> levels;
  std::uint64_t generation = 0;
  {
    ShardedSharedLock lock(m.mutex);
    levels = m.levels;
    generation = m.generation;
    for (const std::uint64_t key : keys) {
      if (m.table.find(key) || m.rejectedLeaves.count(key)) continue;
      const std::uint64_t block = blockKeyOfLeafKey(key);
      const auto b = m.blocks.find(block);
      if (b != m.blocks.end() && b->second) continue;
      unknown.push_back(key);
      if (b == m.blocks.end()) newBlocks.push_back(block);
    }
  }
  if (unknown.empty()) return 0;
  std::sort(newBlocks.begin(), newBlocks.end());
  newBlocks.erase(std::unique(newBlocks.begin(), newBlocks.end()), newBlocks.end());

  // Decide (one exact sample per new block, then per leaf), then fill, all outside the lock.
  std::vector<char> blockOutside(newBlocks.size(), 0);
  std::vector<char> leafOutside(unknown.size(), 0);
  std::vector<double> centreValue(unknown.size(), 0.0);
  std::vector<std::unique_ptr<Leaf>> leaves(unknown.size());
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(std::size_t(0), newBlocks.size(), [&](std::size_t b) {
      const openvdb::Coord o = keyOrigin(newBlocks[b], kBlockLog2);
      const Vec3 c = m.blockCentre(o);
      blockOutside[b] = !m.nearAnyLevel(exact_, c, exact_.sample(c), levels, m.reachBlock);
    });
    tbb::parallel_for(std::size_t(0), unknown.size(), [&](std::size_t u) {
      const auto b = std::lower_bound(newBlocks.begin(), newBlocks.end(), blockKeyOfLeafKey(unknown[u]));
      if (b != newBlocks.end() && *b == blockKeyOfLeafKey(unknown[u]) && blockOutside[b - newBlocks.begin()]) {
        leafOutside[u] = 2;  // decided by its block
        return;
      }
      const Vec3 c = m.leafCentre(keyOrigin(unknown[u], kLeafLog2));
      const FieldSample s = exact_.sample(c);
      centreValue[u] = s.value;
      leafOutside[u] = m.nearAnyLevel(exact_, c, s, levels, m.reachLeaf) ? 0 : 1;
      if (!leafOutside[u]) leaves[u] = std::make_unique<Leaf>(keyOrigin(unknown[u], kLeafLog2), 0.0f, true);
    });
    // All voxels of every new leaf at once, one slab (fixed x) per task, plus with the
    // feature test one more layer on the + sides (9^3) so that every cell whose lower corner
    // is in the leaf can be judged. Within a slab a serpentine walk hands each query its
    // neighbour's hint; the chain is fixed, so values do not depend on how TBB splits work.
    const int dim = options_.exactAtFeatures ? 9 : 8;
    std::vector<std::vector<FieldSample>> apron(unknown.size());
    for (std::size_t u = 0; u < unknown.size(); ++u)
      if (leaves[u]) apron[u].resize(std::size_t(dim) * dim * dim);
    tbb::parallel_for(std::size_t(0), unknown.size() * dim, [&](std::size_t slab) {
      const std::size_t u = slab / dim;
      if (!leaves[u]) return;
      const int i = static_cast<int>(slab % dim);
      FieldQueryHint hint;
      for (int j = 0; j < dim; ++j)
        for (int step = 0; step < dim; ++step) {
          const int k = (j & 1) ? dim - 1 - step : step;
          apron[u][(i * dim + j) * dim + k] = exact_.sample(m.voxelWorld(leaves[u]->origin(), i, j, k), &hint);
        }
    });
    const double limit = options_.toleranceVoxels * m.h;
    tbb::parallel_for(std::size_t(0), unknown.size(), [&](std::size_t u) {
      Leaf* leaf = leaves[u].get();
      if (!leaf) return;
      float* data = leaf->buffer().data();
      for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j)
          for (int k = 0; k < 8; ++k) {
            const int offset = (i << 6) | (j << 3) | k;
            data[offset] = static_cast<float>(apron[u][(i * dim + j) * dim + k].value);
            if (dim == 9 && !cellIsLinear(apron[u].data(), i, j, k, m.h, limit)) leaf->setActiveState(offset, false);
          }
    });
  });

  std::size_t inserted = 0, rejectedNow = 0;
  {
    std::unique_lock<ShardedSharedMutex> lock(m.mutex);
    if (m.generation == generation) {
      for (std::size_t b = 0; b < newBlocks.size(); ++b) m.blocks.emplace(newBlocks[b], blockOutside[b] != 0);
      for (std::size_t u = 0; u < unknown.size(); ++u) {
        if (leafOutside[u] == 1 && m.rejectedLeaves.insert(unknown[u]).second) ++rejectedNow;
        if (!leaves[u] || m.table.find(unknown[u])) continue;  // or another thread filled it meanwhile
        Leaf* leaf = leaves[u].release();
        std::uint32_t slot;
        if (!m.freeSlots.empty()) {
          slot = m.freeSlots.back();
          m.freeSlots.pop_back();
        } else {
          slot = static_cast<std::uint32_t>(m.records.size());
          m.records.emplace_back();
        }
        LeafRecord& r = m.records[slot];
        r.origin = leaf->origin();
        r.centreValue = centreValue[u];
        r.fillSerial = m.nextSerial++;
        r.live = true;
        m.mutableTree().addLeaf(leaf);
        m.table.insert(unknown[u], leaf->buffer().data(), &leaf->getValueMask().getWord<openvdb::Index64>(0), slot);
        ++m.liveLeaves;
        ++inserted;
      }
      // Protect this round's leaves (all of `keys`), then evict older ones past the cap.
      const std::uint32_t now = m.tick.fetch_add(1, std::memory_order_relaxed) + 1;
      for (const std::uint64_t key : keys)
        if (const LeafTable::Entry* e = m.table.find(key))
          m.records[e->slot].lastUse.store(now, std::memory_order_relaxed);
      m.evictOverCap(options_.memoryCapBytes, now);
      m.trackUse.store(2 * m.liveLeaves * m.bytesPerLeaf >= options_.memoryCapBytes, std::memory_order_relaxed);
    }
  }
  m.filled.fetch_add(inserted, std::memory_order_relaxed);
  m.rejected.fetch_add(rejectedNow, std::memory_order_relaxed);
  m.fillSeconds.fetch_add(seconds(start), std::memory_order_relaxed);
  return inserted;
}

FieldSample FieldCache::sample(const Vec3& p, FieldQueryHint* hint) const {
  Impl& m = *impl_;
  Cell cell;
  if (locateCell(p, m.origin, m.invH, cell)) {
    for (int round = 0; round < kFillRounds; ++round) {
      float v[8];
      CellStatus status;
      std::size_t shard;
      {
        ShardedSharedLock lock(m.mutex);
        status = m.gather(cell, v);
        shard = lock.shard();
      }
      if (status == CellStatus::Hit) {
        Impl::ShardCounters& n = m.counters[shard];
        (round == 0 ? n.hits : n.misses).fetch_add(1, std::memory_order_relaxed);
        return trilinear(v, cell.t, m.invH);
      }
      if (status == CellStatus::Feature) {
        m.counters[shard].features.fetch_add(1, std::memory_order_relaxed);
        return exact_.sample(p, hint);
      }
      if (status == CellStatus::Outside) break;
      std::uint64_t keys[8];
      const int n = cornerLeafKeys(cell, keys);
      ensureLeaves(std::vector<std::uint64_t>(keys, keys + n));
    }
  }
  m.counters[ShardedSharedMutex::threadShard()].fallbacks.fetch_add(1, std::memory_order_relaxed);
  return exact_.sample(p, hint);
}

void FieldCache::sampleBatch(const std::vector<Vec3>& points, std::vector<FieldSample>& out) const {
  out.resize(points.size());
  for (std::size_t begin = 0; begin < points.size(); begin += kChunkPoints)
    sampleChunk(points, begin, std::min(points.size(), begin + kChunkPoints), out);
}

void FieldCache::sampleChunk(const std::vector<Vec3>& points, std::size_t begin, std::size_t end,
                             std::vector<FieldSample>& out) const {
  Impl& m = *impl_;
  enum : std::uint8_t { kPending, kDone, kExact };
  std::vector<std::uint8_t> state(end - begin, kPending);
  for (int round = 0;; ++round) {
    std::atomic<std::size_t> pending{0};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 256), [&](const tbb::blocked_range<std::size_t>& r) {
      std::size_t served = 0, exact = 0, features = 0, missing = 0, shard;
      {
        ShardedSharedLock lock(m.mutex);
        shard = lock.shard();
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          std::uint8_t& st = state[i - begin];
          if (st != kPending) continue;
          Cell cell;
          float v[8];
          const CellStatus status = locateCell(points[i], m.origin, m.invH, cell) ? m.gather(cell, v) : CellStatus::Outside;
          if (status == CellStatus::Hit) {
            out[i] = trilinear(v, cell.t, m.invH);
            st = kDone;
            ++served;
          } else if (status == CellStatus::Feature) {
            st = kExact;
            ++features;
          } else if (status == CellStatus::Outside || round == kFillRounds) {
            st = kExact;
            ++exact;
          } else {
            ++missing;
          }
        }
      }
      // Outside the lock: the exact field is slow. No hint, so answers do not depend on
      // how TBB splits the batch.
      for (std::size_t i = r.begin(); i != r.end(); ++i)
        if (state[i - begin] == kExact) {
          out[i] = exact_.sample(points[i]);
          state[i - begin] = kDone;
        }
      Impl::ShardCounters& n = m.counters[shard];
      (round == 0 ? n.hits : n.misses).fetch_add(served, std::memory_order_relaxed);
      n.fallbacks.fetch_add(exact, std::memory_order_relaxed);
      n.features.fetch_add(features, std::memory_order_relaxed);
      pending.fetch_add(missing, std::memory_order_relaxed);
    });
    if (pending.load() == 0) return;
    // The leaves the pending points need, filled together in parallel.
    std::vector<std::uint64_t> keys;
    for (std::size_t i = begin; i != end; ++i) {
      Cell cell;
      if (state[i - begin] != kPending || !locateCell(points[i], m.origin, m.invH, cell)) continue;
      std::uint64_t k[8];
      const int n = cornerLeafKeys(cell, k);
      keys.insert(keys.end(), k, k + n);
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    ensureLeaves(keys);
  }
}

bool FieldCache::isCached(const Vec3& p) const {
  const Impl& m = *impl_;
  Cell cell;
  if (!locateCell(p, m.origin, m.invH, cell)) return false;
  float v[8];
  ShardedSharedLock lock(m.mutex);
  return m.gather(cell, v) == CellStatus::Hit;
}

double FieldCache::levelDistanceBound(const Vec3& p, double level, const FieldSample& s) const {
  const Impl& m = *impl_;
  Cell cell;
  bool cached = false, sculpted = false;
  SculptStepBound e;
  const double gap = std::abs(s.value - level);
  if (locateCell(p, m.origin, m.invH, cell)) {
    float v[8];
    ShardedSharedLock lock(m.mutex);
    cached = m.gather(cell, v) == CellStatus::Hit;
    sculpted = !m.reachSculpts.empty();
    // The gap lets p's own index cell decide most steps (the 27-cell block only near its
    // walls); the step taken below, gap / (sqrt(3) (1 + L)), is shorter than the one that
    // decision assumes, so it stays safe.
    if (cached && sculpted) e = m.reachIndex.stepBound(p, m.reachSculpts, gap);
  }
  if (!cached) return exact_.levelDistanceBound(p, level, s);
  // Each axis slope of the interpolant is a blend of corner differences, each at most the
  // field's Lipschitz constant L over the cell: |grad| <= sqrt(3) L. Strokes whose support
  // comes within sqrt(3) voxels of the segment are counted, and it never enters another.
  if (!sculpted) return gap / kSqrt3;
  return std::min(gap / (kSqrt3 * (1.0 + e.lipschitz)), e.supportDistance);
}

void FieldCache::setActiveLevels(std::vector<double> levels) {
  for (const double l : levels)
    if (!std::isfinite(l)) throw ArgumentError("FieldCache::setActiveLevels", "levels must be finite");
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  Impl& m = *impl_;
  std::unique_lock<ShardedSharedMutex> lock(m.mutex);
  m.levels = std::move(levels);
  ++m.generation;
  // Rejections were decided for the old levels.
  m.rejectedLeaves.clear();
  m.blocks.clear();
  for (std::uint32_t slot = 0; slot < m.records.size(); ++slot) {
    const LeafRecord& r = m.records[slot];
    if (!r.live) continue;
    FieldSample centre;
    centre.value = r.centreValue;
    if (!m.nearAnyLevel(exact_, m.leafCentre(r.origin), centre, m.levels, m.reachLeaf)) {
      m.removeLeaf(slot);
      m.released.fetch_add(1, std::memory_order_relaxed);
    }
  }
}

std::vector<double> FieldCache::activeLevels() const {
  ShardedSharedLock lock(impl_->mutex);
  return impl_->levels;
}

void FieldCache::invalidate(const Aabb& box) {
  Impl& m = *impl_;
  std::unique_lock<ShardedSharedMutex> lock(m.mutex);
  ++m.generation;
  m.rebuildReachSculpts(exact_);
  if (box.empty()) return;
  // A leaf at index origin o holds voxel centres origin + (o .. o+7) h along each axis.
  for (std::uint32_t slot = 0; slot < m.records.size(); ++slot) {
    const LeafRecord& r = m.records[slot];
    if (!r.live) continue;
    bool touches = true;
    for (int k = 0; k < 3; ++k)
      touches = touches && m.origin[k] + r.origin[k] * m.h <= box.hi[k] &&
                m.origin[k] + (r.origin[k] + 7) * m.h >= box.lo[k];
    if (touches) {
      m.removeLeaf(slot);
      m.invalidated.fetch_add(1, std::memory_order_relaxed);
    }
  }
  // Outside the box the field is unchanged, so a rejection stays valid unless the new
  // support comes within the test's reach (eq. 9 never steps into a support).
  for (auto it = m.rejectedLeaves.begin(); it != m.rejectedLeaves.end();)
    it = box.distance(m.leafCentre(keyOrigin(*it, kLeafLog2))) <= m.reachLeaf ? m.rejectedLeaves.erase(it) : std::next(it);
  for (auto it = m.blocks.begin(); it != m.blocks.end();) {
    const openvdb::Coord o = keyOrigin(it->first, kBlockLog2);
    const Vec3 c = m.blockCentre(o);
    it = box.distance(c) <= m.reachBlock ? m.blocks.erase(it) : std::next(it);
  }
}

std::vector<double> FieldCache::crossCheck(const std::vector<Vec3>& points) const {
  Impl& m = *impl_;
  std::vector<FieldSample> cached;
  sampleBatch(points, cached);
  std::vector<double> error(points.size(), 0.0);
  tbb::parallel_for(std::size_t(0), points.size(), [&](std::size_t i) {
    error[i] = std::abs(cached[i].value - exact_.sample(points[i]).value) * m.invH;
  });
  double worst = 0.0;
  for (const double e : error) worst = std::max(worst, e);
  atomicMax(m.maxErrorVoxels, worst);
  m.crossChecked.fetch_add(points.size(), std::memory_order_relaxed);
  return error;
}

std::size_t FieldCache::fillBands(const std::vector<Vec3>& seeds, const std::function<bool(std::size_t)>& keepGoing) {
  Impl& m = *impl_;
  std::unordered_set<std::uint64_t> visited;
  std::vector<std::uint64_t> frontier;
  for (const Vec3& p : seeds) {
    Cell cell;
    if (!locateCell(p, m.origin, m.invH, cell)) continue;
    std::uint64_t k[8];
    const int n = cornerLeafKeys(cell, k);
    for (int j = 0; j < n; ++j)
      if (visited.insert(k[j]).second) frontier.push_back(k[j]);
  }
  std::size_t total = 0;
  while (!frontier.empty()) {
    total += ensureLeaves(frontier);
    if (keepGoing && !keepGoing(total)) break;
    std::vector<std::uint64_t> next;
    {
      ShardedSharedLock lock(m.mutex);
      if (m.liveLeaves * m.bytesPerLeaf >= options_.memoryCapBytes) break;
      for (const std::uint64_t key : frontier) {
        if (!m.table.find(key)) continue;  // outside: do not grow
        const int x = unpackAxis(key, 42), y = unpackAxis(key, 21), z = unpackAxis(key, 0);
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

std::vector<CachedLeaf> FieldCache::residentLeaves(bool withValues) const {
  const Impl& m = *impl_;
  ShardedSharedLock lock(m.mutex);
  std::vector<CachedLeaf> out;
  out.reserve(m.liveLeaves);
  for (const LeafRecord& r : m.records) {
    if (!r.live) continue;
    CachedLeaf c;
    c.originIndex = {r.origin.x(), r.origin.y(), r.origin.z()};
    c.voxelCentresWorld.extend(m.voxelWorld(r.origin, 0, 0, 0));
    c.voxelCentresWorld.extend(m.voxelWorld(r.origin, 7, 7, 7));
    c.fillSerial = r.fillSerial;
    if (withValues) {
      const float* d = m.tree().probeConstLeaf(r.origin)->buffer().data();
      c.values.assign(d, d + Leaf::SIZE);
    }
    out.push_back(std::move(c));
  }
  return out;
}

FieldCacheStats FieldCache::stats() const {
  const Impl& m = *impl_;
  FieldCacheStats s;
  s.leavesFilled = m.filled.load();
  s.leavesEvicted = m.evicted.load();
  s.leavesInvalidated = m.invalidated.load();
  s.leavesReleased = m.released.load();
  s.leavesRejected = m.rejected.load();
  for (const Impl::ShardCounters& n : m.counters) {
    s.hits += n.hits.load();
    s.misses += n.misses.load();
    s.exactFallbacks += n.fallbacks.load();
    s.featureFallbacks += n.features.load();
  }
  s.fillSeconds = m.fillSeconds.load();
  s.maxErrorVoxels = m.maxErrorVoxels.load();
  s.crossChecked = m.crossChecked.load();
  ShardedSharedLock lock(m.mutex);
  s.leavesResident = m.liveLeaves;
  s.leafBytes = m.liveLeaves * m.bytesPerLeaf;
  // Hash containers: about a key, a pointer and a bucket slot per entry.
  s.bytes = m.grid->memUsage() + m.records.size() * sizeof(LeafRecord) +
            m.table.memoryBytes() + (m.rejectedLeaves.size() + m.blocks.size()) * 3 * sizeof(void*);
  return s;
}

}  // namespace overcoat
