#pragma once
// The sparse cache of one proxy's canvas field (DESIGN.md §3), a second implementation of
// CanvasField: consumers switch between it and the exact ProxyField freely.
//
// Each voxel of the lattice near the levels in use holds F = f_P - sum of the grid kernels and
// its gradient, in fixed point, in 8^3 leaves of an OpenVDB tree. Voxels are filled one by one
// from the exact field as queries first need them, and the proxy distance is never refilled:
// a sculpt stroke adds its kernel over the filled voxels of its support, undo takes it back.
// Queries are the corrected trilinear interpolant of the corners (cell_interpolant.h); rays
// walk the leaves and cells and find the interpolant's root per cell (traceLevel).
//
// The cache keeps itself fresh: every query first compares the exact field's sculpt revision
// with the one it applied and catches up, so a query on a stale cache cannot happen.
//
// Threading: every const member function may be called from any number of threads at once.
// The exact ProxyField is not: addSculpt()/removeLastSculpt() must not overlap any query, nor
// the background fill (startPrefill) unless it is paused (PrefillPause).
// setActiveLevels() may run concurrently with queries.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "field/proxy_field.h"
#include "util/interrupter.h"

namespace overcoat {

class BandPrefill;

struct FieldCacheOptions {
  double voxelSize = 0.0;            // world units; <= 0: derived, proxy bbox diagonal / 256
  double bandHalfWidthVoxels = 3.0;  // voxels; queries within this of an active level are
                                     // served from the grid, the voxels they need are filled
  double toleranceVoxels = 0.05;     // voxels; cached-vs-exact error above which the embedder polishes
  std::size_t memoryCapBytes = 512u << 20;   // bytes of leaves; least recently used leaves are
                                             // evicted past it
  bool exactAtFeatures = true;  // cells where the proxy's gradient turns sharply (sharp proxy
                                // edges, the medial axis) are answered by the exact field
  double minGridSculptRadiusVoxels = 4.0;  // voxels; narrower sculpt kernels are evaluated
                                           // exactly at each query instead of on the grid
};

struct FieldCacheStats {
  std::uint64_t voxelsFilled = 0;       // exact evaluations stored (a voxel refilled after eviction counts again)
  std::uint64_t leavesAllocated = 0;    // leaves created (empty, filled voxel by voxel)
  std::uint64_t leavesEvicted = 0;      // dropped by the memory cap (LRU)
  std::uint64_t leavesInvalidated = 0;  // dropped because their values went stale: 0 by design,
                                        // sculpts update voxels in place
  std::uint64_t leavesRejected = 0;     // leaves found outside every band (queries there are exact)
  std::uint64_t leavesResident = 0;     // leaves held now
  std::uint64_t hits = 0;               // samples served from the grid without filling a voxel
  std::uint64_t misses = 0;             // samples served from the grid after filling voxels
  std::uint64_t exactFallbacks = 0;     // samples outside every band, answered by the exact field
  std::uint64_t featureFallbacks = 0;   // samples in a cell at a proxy feature, answered exactly
  std::uint64_t sculptKernelsApplied = 0;   // grid kernels added or taken back
  std::uint64_t sculptVoxelsUpdated = 0;    // filled voxels those updates changed
  std::uint64_t gridSculpts = 0;        // kernels held on the grid now
  std::uint64_t exactSculpts = 0;       // kernels too narrow for the grid, evaluated per query
  std::uint64_t traces = 0;             // rays walked through the grid (traceLevel)
  std::uint64_t traceCells = 0;         // cells those rays visited
  std::size_t bytes = 0;                // OpenVDB tree, bookkeeping, table and band decisions
  std::size_t leafBytes = 0;            // the part the memory cap applies to
  double fillSeconds = 0.0;             // wall-clock seconds spent filling voxels, summed over threads
  double sculptUpdateSeconds = 0.0;     // wall-clock seconds spent applying kernels
  std::uint64_t prefillLeaves = 0;      // leaves the background fill completed (startPrefill)
  double prefillSeconds = 0.0;          // its thread's wall-clock seconds in its steps
  bool prefillRunning = false;          // it has leaves left to visit
  double maxErrorVoxels = 0.0;          // largest |cached - exact| seen by crossCheck, voxels
  std::uint64_t crossChecked = 0;       // points crossCheck compared

  // hits / all samples; 0 before any sample.
  double hitRate() const;
};

// A leaf as seen from outside, for tests and tools.
struct CachedLeaf {
  std::array<int, 3> originIndex{};  // index of the leaf's first voxel (multiples of 8); see voxelOriginWorld
  Aabb voxelCentresWorld;            // box of the leaf's 8^3 voxel centres, world units
  std::uint64_t serial = 0;          // unique per allocation; unchanged while the leaf stays resident
  int filledVoxels = 0;
  std::vector<float> values;  // 512 F values (world units), NaN where not filled; voxel (i,j,k)
                              // at i*64 + j*8 + k, i along x, at voxelCentresWorld.lo + voxelSize * (i,j,k)
};

class FieldCache final : public CanvasField {
 public:
  // Caches `exact`, which must outlive the cache. Active levels start as {0}. Throws
  // ArgumentError for a non-finite voxel size, a band or tolerance that is not positive
  // and finite, a cap below one leaf, or a voxel size too small for the proxy (> 2^20 across).
  explicit FieldCache(const ProxyField& exact, FieldCacheOptions options = {});
  ~FieldCache() override;
  FieldCache(const FieldCache&) = delete;
  FieldCache& operator=(const FieldCache&) = delete;

  // Value and gradient at pWorld (world units): the grid's interpolant where pWorld lies in an
  // active band (filling the voxels it needs first), else the exact field (`hint` is passed
  // on to the exact queries).
  FieldSample sample(const Vec3& pWorld, FieldQueryHint* hint = nullptr) const override;

  // A safe sphere-tracing step (world units) for the field this cache serves: in grid cells
  // |V - level| over the cell's Lipschitz bound, within the cell; elsewhere the exact eq. 9.
  double levelDistanceBound(const Vec3& pWorld, double level, const FieldSample& s) const override;

  // The frontmost crossing of `level` along the ray. For a level within the band of an active
  // level: walks blocks, leaves and cells along the ray (skipping those outside every band) and
  // finds the interpolant's root per cell, eq. 9 sphere tracing in cells the exact field
  // serves; for any other level, sphere tracing with levelDistanceBound.
  SphereTraceResult traceLevel(const Vec3& originWorld, const Vec3& directionUnit, double level, double tMin,
                               const SphereTraceOptions& options) const override;

  // The exact field's bounds (world units).
  Aabb bounds() const override;

  // Sets the levels (field units) whose bands are cached; filled voxels are kept. Throws
  // ArgumentError for a non-finite level.
  void setActiveLevels(std::vector<double> levels);
  std::vector<double> activeLevels() const;

  // The embedder's cross-check: |cached - exact| in voxels at each point (0 where the cache
  // answers exactly). Records the largest error in the statistics.
  std::vector<double> crossCheck(const std::vector<Vec3>& pointsWorld) const;

  // Fills every voxel of the leaves of the active bands reachable, leaf by neighbouring leaf,
  // from the leaves holding seedsWorld (for export, and to compare with an eager build).
  // Returns the number of leaves completed. Stops growing when the memory cap is reached.
  // After each wave asks `interrupter` (may be null; no percent: the band's size is not known
  // until it is filled) and throws InterruptedError when it says stop; the leaves filled by
  // then stay, each whole.
  std::size_t fillBands(const std::vector<Vec3>& seedsWorld, Interrupter* interrupter = nullptr);

  // Starts filling the active bands ahead of need on a low-priority thread of its own: a flood
  // over the band's leaves from seeds on the proxy at each active level, taken up again when
  // levels change, until the bands are full or 3/4 of the memory cap is used. Answers, traceLevel's
  // included, do not depend on it. A second call does nothing. While it runs, the exact
  // field's sculpts may change only under a PrefillPause.
  void startPrefill();
  // Holds the background fill between two steps for its lifetime (none started: does nothing).
  class PrefillPause {
   public:
    explicit PrefillPause(const FieldCache& cache);
    ~PrefillPause();
    PrefillPause(const PrefillPause&) = delete;
    PrefillPause& operator=(const PrefillPause&) = delete;

   private:
    BandPrefill* prefill_;
  };

  // Copies of the resident leaves (values only when withValues), in no particular order.
  std::vector<CachedLeaf> residentLeaves(bool withValues = true) const;

  // True when a query at pWorld would be answered from filled voxels right now (fills nothing).
  bool isCached(const Vec3& pWorld) const;

  double voxelSize() const { return voxelSize_; }  // world units
  // World position of voxel (0,0,0)'s centre: voxel (i,j,k) lies at voxelOriginWorld() +
  // voxelSize() (i,j,k). Chosen so the proxy sits inside one OpenVDB root child.
  Vec3 voxelOriginWorld() const;
  double bandHalfWidthVoxels() const { return options_.bandHalfWidthVoxels; }
  double toleranceVoxels() const { return options_.toleranceVoxels; }
  const FieldCacheOptions& options() const { return options_; }
  FieldCacheStats stats() const;
  const ProxyField& exact() const { return exact_; }

  struct Impl;

 private:
  const ProxyField& exact_;
  FieldCacheOptions options_;
  double voxelSize_ = 0.0;
  std::unique_ptr<Impl> impl_;
};

}  // namespace overcoat
