#pragma once
// FieldCache's state, shared by its .cpp files (field_cache.cpp, grid_ray_tracer.cpp). Not a
// public header: nothing outside src/cache includes it.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "cache/band_classifier.h"
#include "cache/cell_interpolant.h"
#include "cache/field_cache.h"
#include "cache/leaf_store.h"
#include "cache/sculpt_grid.h"
#include "cache/sharded_shared_mutex.h"
#include "cache/voxel_lattice.h"

namespace overcoat {

class BandPrefill;

// What a cell lookup found. Hit: the corners are filled and the cell interpolates. Feature: the
// corners are filled but the proxy turns sharply in the cell (the exact field answers).
// Outside: the cell's leaf lies outside every band. MissingLeaf: a leaf must be allocated first.
enum class CellLookup { Hit, Feature, Outside, MissingLeaf };

struct CellCorners {
  const VoxelSample* corner[8] = {};
  CacheLeaf* leaf = nullptr;  // the leaf of the cell's lower corner
  bool filledAny = false;     // the lookup filled voxels
};

struct FieldCache::Impl {
  Impl(const ProxyField& exact, const FieldCacheOptions& options, const VoxelLattice& lattice);

  const ProxyField& exact;
  FieldCacheOptions options;
  VoxelLattice lattice;
  FixedPoint fixed;
  std::size_t capLeaves = 0;  // resident leaves kept, the pool's taken from the memory cap
  static std::size_t leavesUnderCap(const FieldCacheOptions& options);
  static std::size_t poolLeavesFor(const FieldCacheOptions& options);

  // Readers hold their shard while they read or fill voxels; structure changes (leaves
  // allocated or evicted, sculpts applied, band decisions) hold it exclusively.
  mutable ShardedSharedMutex mutex;
  mutable LeafStore leaves;
  BandClassifier band;
  SculptGrid sculpts;
  std::vector<double> levels{0.0};
  std::uint64_t levelsGeneration = 0;  // bumped with the levels: band decisions made before are dropped

  std::atomic<std::uint32_t> tick{1};  // LRU clock: advances once per leaf allocation

  // Per-sample counters, one cache line per lock shard so that threads do not share them.
  struct alignas(64) ShardCounters {
    std::atomic<std::uint64_t> hits{0}, misses{0}, fallbacks{0}, features{0}, voxels{0}, fillNanos{0}, traces{0},
        traceCells{0};
  };
  mutable std::array<ShardCounters, ShardedSharedMutex::kShards> counters;
  std::atomic<std::uint64_t> allocated{0}, evicted{0}, rejected{0}, kernelsApplied{0}, voxelsUpdated{0},
      crossChecked{0};
  std::atomic<double> sculptSeconds{0.0}, maxErrorVoxels{0.0};

  // Applies the exact field's sculpt changes if there are any. No lock held by the caller.
  void ensureFresh();
  // Looks the cell up, filling the voxels it needs; caller holds the shared lock. forQuery:
  // the cell's own leaf must lie in a band (else Outside). On MissingLeaf, missingKey names
  // the leaf to allocate and missingForQuery whether it must be classified first.
  CellLookup lookupCell(const Cell& cell, bool forQuery, CellCorners& out, FieldQueryHint* hint,
                        std::uint64_t& missingKey, bool& missingForQuery) const;
  // True when the cell's eight corners are filled (fills nothing; shared lock held).
  bool cellFilled(const Cell& cell) const;
  // Makes sure the leaf exists: classified first when forQuery (it may be rejected instead).
  // No lock held by the caller.
  void ensureLeaf(std::uint64_t leafKey, bool forQuery);
  // The same with the exclusive lock already held, and nothing evicted.
  void ensureLeafLocked(std::uint64_t leafKey, bool forQuery);
  // A query's lookup under the exclusive lock (after its leaves kept being evicted between
  // rounds): allocates what the cell needs, reads it, then evicts over the cap.
  FieldSample sampleExclusively(const Cell& cell, const Vec3& pWorld, FieldQueryHint* hint);
  // Stores the leaf's voxels not filled yet from proxy samples taken at their centres
  // (voxelOffsetInLeaf order), the grid kernels subtracted, as fillVoxel would. Takes the
  // shared lock. False when the leaf is gone or the sculpts changed since (nothing stored).
  bool storeProxySamples(std::uint64_t leafKey, const FieldSample* proxy);
  // Fills one voxel from the exact field (shared lock held).
  void fillVoxel(CacheLeaf& leaf, int offset, FieldQueryHint* hint) const;
  // Its claim bit taken (shared lock held): stores the voxel's F, from the proxy sample at its
  // centre less the grid kernels, and its proxy normal, then sets its filled bit.
  void writeVoxel(CacheLeaf& leaf, int offset, const FieldSample& proxy) const;
  Vec3 voxelCentreWorld(const CacheLeaf& leaf, int offset) const;
  // The interpolant at fractions t of the looked-up cell, with the narrow kernels (shared lock held).
  FieldSample interpolate(const CellCorners& cell, const double t[3], const Vec3& pWorld) const;
  // Exclusive lock held: inserts the leaf of `key` (or rejects it: forQuery and outside) and
  // records its band; evict: trims the cache to its cap, sparing leaves stamped this round.
  void placeLeaf(std::uint64_t leafKey, bool forQuery, bool outside, bool evict);
  void evictOverCap(std::uint32_t protectedStamp);
  // The leaf has a band decision, or is known to lie outside (lock held).
  bool leafDecided(std::uint64_t leafKey) const;
  static std::uint64_t blockOfLeaf(std::uint64_t leafKey);
  std::size_t shardOf() const { return ShardedSharedMutex::threadShard(); }

  // The background fill (startPrefill), if started. Last: it stops before the rest goes.
  std::unique_ptr<BandPrefill> prefill;
};

}  // namespace overcoat
