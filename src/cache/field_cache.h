#pragma once
// The sparse cache of one proxy's canvas field (DESIGN.md §3): exact field values at voxel
// centres, kept in an OpenVDB FloatGrid, filled lazily one 8^3 leaf at a time and only
// near the levels the artist is using ("active levels"). A second implementation of
// CanvasField: consumers switch between it and the exact ProxyField freely.
//
// Threading: every const member function may be called from any number of threads at
// once. invalidate() and setActiveLevels() may run concurrently with queries too. The
// exact ProxyField itself is not: addSculpt()/removeLastSculpt() must not overlap any
// query, and invalidate() must follow them before the next query.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "field/proxy_field.h"

namespace overcoat {

struct FieldCacheOptions {
  double voxelSize = 0.0;            // world units; <= 0: derived, proxy bbox diagonal / 256
  double bandHalfWidthVoxels = 3.0;  // voxels; queries within this of an active level are
                                     // served from the cache, the leaves they need are filled
  double toleranceVoxels = 0.05;     // voxels; cached-vs-exact error above which the embedder polishes
  std::size_t memoryCapBytes = 512u << 20;  // bytes of filled leaves; least recently used
                                            // leaves are evicted past it
  bool exactAtFeatures = true;  // cells whose corner samples are not near-linear (sharp proxy
                                // edges, the medial axis) are answered by the exact field;
                                // costs a 9^3 instead of 8^3 exact fill per leaf
};

struct FieldCacheStats {
  std::uint64_t leavesFilled = 0;       // leaf fills (a leaf refilled after eviction counts again)
  std::uint64_t leavesEvicted = 0;      // dropped by the memory cap (LRU)
  std::uint64_t leavesInvalidated = 0;  // dropped by invalidate()
  std::uint64_t leavesReleased = 0;     // dropped by setActiveLevels(): no active band needs them
  std::uint64_t leavesRejected = 0;     // leaves found outside every band, so never filled
  std::uint64_t leavesResident = 0;     // filled leaves held now
  std::uint64_t hits = 0;               // samples served from leaves already filled
  std::uint64_t misses = 0;             // samples served from the cache after filling leaves
  std::uint64_t exactFallbacks = 0;     // samples outside every band, answered by the exact field
  std::uint64_t featureFallbacks = 0;   // samples in the band, in a cell judged non-linear at
                                        // fill time (exactAtFeatures), answered exactly
  std::size_t bytes = 0;                // OpenVDB tree (leaves and internal nodes) + bookkeeping
  std::size_t leafBytes = 0;            // the part the memory cap applies to
  double fillSeconds = 0.0;             // wall-clock seconds spent filling, summed over callers
  double maxErrorVoxels = 0.0;          // largest |cached - exact| seen by crossCheck, voxels
  std::uint64_t crossChecked = 0;       // points crossCheck compared

  // hits / all samples; 0 before any sample.
  double hitRate() const;
};

// A filled leaf as seen from outside, for tests and tools.
struct CachedLeaf {
  std::array<int, 3> originIndex{};  // index of the leaf's first voxel (multiples of 8); see voxelOriginWorld
  Aabb voxelCentresWorld;        // box of the leaf's 8^3 voxel centres, world units
  std::uint64_t fillSerial = 0;  // unique per fill; unchanged while the leaf stays resident
  std::vector<float> values;     // 512 field values; voxel (i,j,k) at i*64 + j*8 + k, i along x,
                                 // at voxelCentresWorld.lo + voxelSize * (i,j,k)
};

class FieldCache final : public CanvasField {
 public:
  // Caches `exact`, which must outlive the cache. Active levels start as {0}. Throws
  // ArgumentError for a non-finite voxel size, a band or tolerance that is not positive
  // and finite, a zero memory cap, or a voxel size too small for the proxy (> 2^20 across).
  explicit FieldCache(const ProxyField& exact, FieldCacheOptions options = {});
  ~FieldCache() override;
  FieldCache(const FieldCache&) = delete;
  FieldCache& operator=(const FieldCache&) = delete;

  // Trilinear value and the gradient of the same interpolant at pWorld (world units), from
  // the cache when pWorld lies in an active band (filling the leaves it needs first), else
  // from the exact field (`hint` is passed on there; cache hits leave it unchanged).
  FieldSample sample(const Vec3& pWorld, FieldQueryHint* hint = nullptr) const override;

  // Same for every point: finds the missing leaves of the whole batch, fills them in
  // parallel, then samples in parallel. out is resized to pointsWorld.size().
  void sampleBatch(const std::vector<Vec3>& pointsWorld, std::vector<FieldSample>& out) const override;

  // Safe sphere-tracing step (world units) for the field this cache serves: where pWorld is
  // cached, |s.value - level| over the trilinear interpolant's Lipschitz bound sqrt(3) (1 + sum
  // |K_j| 3/(2 R_j)) (sculpts within sqrt(3) voxels counted); elsewhere the exact field's eq. 9.
  double levelDistanceBound(const Vec3& pWorld, double level, const FieldSample& s) const override;

  // The exact field's bounds (world units).
  Aabb bounds() const override;

  // Sets the levels (field units) whose bands are cached. Leaves still needed by a remaining
  // level are kept, the others released. Throws ArgumentError for a non-finite level.
  void setActiveLevels(std::vector<double> levels);
  std::vector<double> activeLevels() const;

  // Drops exactly the filled leaves whose voxel centres' box touches boundsWorld (world
  // units); the next query refills them. Call after ProxyField::addSculpt (or
  // removeLastSculpt) with the stroke's supportBounds().
  void invalidate(const Aabb& boundsWorld);

  // The embedder's cross-check: |cached - exact| in voxels at each point (0 where the cache
  // answers exactly). Records the largest error in the statistics.
  std::vector<double> crossCheck(const std::vector<Vec3>& pointsWorld) const;

  // Eagerly fills every leaf of the active bands reachable, leaf by neighbouring leaf, from
  // the leaves holding seedsWorld (for export, and to compare with an eager build). Returns
  // the number of leaves filled. Stops growing when the memory cap is reached, or when
  // `keepGoing` (called after each wave with the leaves filled so far) returns false.
  std::size_t fillBands(const std::vector<Vec3>& seedsWorld,
                        const std::function<bool(std::size_t leavesFilled)>& keepGoing = {});

  // Copies of the filled leaves (values only when withValues), in no particular order.
  std::vector<CachedLeaf> residentLeaves(bool withValues = true) const;

  // True when a query at pWorld would be answered from filled leaves right now (fills nothing).
  bool isCached(const Vec3& pWorld) const;

  double voxelSize() const { return voxelSize_; }           // world units
  // World position of voxel (0,0,0)'s centre: voxel (i,j,k) lies at voxelOriginWorld() +
  // voxelSize() (i,j,k). Chosen so the proxy sits inside one OpenVDB root child.
  Vec3 voxelOriginWorld() const { return voxelOriginWorld_; }
  double bandHalfWidthVoxels() const { return options_.bandHalfWidthVoxels; }
  double toleranceVoxels() const { return options_.toleranceVoxels; }
  const FieldCacheOptions& options() const { return options_; }
  FieldCacheStats stats() const;
  const ProxyField& exact() const { return exact_; }

 private:
  struct Impl;
  std::size_t ensureLeaves(const std::vector<std::uint64_t>& leafKeys) const;
  void sampleChunk(const std::vector<Vec3>& pointsWorld, std::size_t begin, std::size_t end,
                   std::vector<FieldSample>& out) const;

  const ProxyField& exact_;
  FieldCacheOptions options_;
  double voxelSize_ = 0.0;
  Vec3 voxelOriginWorld_ = Vec3::Zero();
  std::unique_ptr<Impl> impl_;
};

}  // namespace overcoat
