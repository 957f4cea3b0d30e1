// FieldCache::traceLevel: rays through the grid the way OpenVDB's ray intersectors walk a
// level set. A hierarchical DDA skips blocks (32^3 voxels) and leaves outside every band; in
// a leaf it visits cell after cell and finds the root of the cell's interpolant on the ray's
// segment. Cells the exact field serves (proxy features) are sphere-traced with eq. 9.

#include <algorithm>
#include <cmath>
#include <limits>

#include "cache/field_cache_impl.h"
#include "field/sphere_trace.h"

namespace overcoat {
namespace {

constexpr int kRootDepth = 4;        // cell segments are halved up to this often to rule out a root
constexpr int kRefineIterations = 60;
constexpr double kApproachVoxels = 1.5;  // exact eq. 9 steps at least this long skip unfilled cells
constexpr double kSkipMarginVoxels = 0.5;  // how far from the level a skip stops, in voxels

struct RayInVoxels {
  Vec3 u0;   // voxel coordinates of the origin
  Vec3 dv;   // voxel coordinates per unit of t
  Vec3 invDv;
};

// t where the ray leaves the axis-aligned region [lo, lo + dim) of voxel coordinates.
double regionExit(const RayInVoxels& r, const int lo[3], int dim) {
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (r.dv[k] > 0.0) t = std::min(t, (lo[k] + dim - r.u0[k]) * r.invDv[k]);
    else if (r.dv[k] < 0.0) t = std::min(t, (lo[k] - r.u0[k]) * r.invDv[k]);
  }
  return t;
}

// A little past t, so that the point lies in the next region.
double nudge(double t) { return t + 1e-9 * (1.0 + std::abs(t)); }

}  // namespace

SphereTraceResult FieldCache::traceLevel(const Vec3& o, const Vec3& d, double level, double tMin,
                                         const SphereTraceOptions& options) const {
  Impl& m = *impl_;
  m.ensureFresh();
  bool nearActive = false;
  {
    ShardedSharedLock lock(m.mutex);
    const double margin = m.band.levelMarginVoxels() * m.lattice.h;
    const auto it = std::lower_bound(m.levels.begin(), m.levels.end(), level - margin);
    nearActive = it != m.levels.end() && *it <= level + margin;
  }
  // The skipped regions were judged for the active levels only.
  if (!nearActive) return CanvasField::traceLevel(o, d, level, tMin, options);

  SphereTraceResult result;
  TraceInterval span;
  if (!traceInterval(*this, o, d, level, tMin, options, span)) return result;
  const double tEnter = span.tEnter, tExit = span.tExit, tol = span.hitTolerance;
  const double scale = std::max(bounds().diagonal(), 1e-12);

  RayInVoxels ray;
  ray.u0 = m.lattice.voxelCoordinates(o);
  ray.dv = d * m.lattice.invH;
  for (int k = 0; k < 3; ++k) ray.invDv[k] = ray.dv[k] != 0.0 ? 1.0 / ray.dv[k] : 0.0;
  const std::int64_t stepLimit = 64 * std::int64_t(std::max(options.maxSteps, 1));
  std::int64_t steps = 0;
  FieldQueryHint hint;

  const auto hit = [&](double t, const FieldSample& s) {
    result.status = SphereTraceStatus::Hit;
    result.t = t;
    result.sample = s;
    result.steps = static_cast<int>(std::min<std::int64_t>(steps, std::numeric_limits<int>::max()));
    Impl::ShardCounters& n = m.counters[m.shardOf()];
    n.traces.fetch_add(1, std::memory_order_relaxed);
    n.traceCells.fetch_add(static_cast<std::uint64_t>(steps), std::memory_order_relaxed);
    return result;
  };
  // Sphere tracing of a field `sampleAt` with a safe step `boundAt` on [t, tEnd]; true on a hit.
  const auto sphereSegment = [&](double& t, double tEnd, auto&& sampleAt, auto&& boundAt, FieldSample& out) {
    for (int k = 0; k < options.maxSteps && t <= tEnd; ++k) {
      ++steps;
      const Vec3 p = o + t * d;
      out = sampleAt(p);
      if (std::abs(out.value - level) <= tol) return true;
      t += std::max(boundAt(p, out), 1e-9 * scale);
    }
    return false;
  };

  double t = tEnter;
  double probeAfter = t;  // no exact approach step before this depth
  bool offLattice = false;
  while (t <= tExit && steps < stepLimit) {
    const double tProbe = nudge(t);
    Cell cell;
    if (!m.lattice.locate(o + tProbe * d, cell)) {
      offLattice = true;
      break;
    }
    const std::uint64_t leafKey = leafKeyOfVoxel(cell.i[0], cell.i[1], cell.i[2]);

    // What to do next, decided under the shared lock; leaves are allocated with no lock held.
    enum class Next { Continue, Allocate, Done } next = Next::Continue;
    std::uint64_t allocateKey = 0;
    bool allocateForQuery = true;
    {
      ShardedSharedLock lock(m.mutex);
      CacheLeaf* leaf = m.leaves.find(leafKey);
      if (!leaf) {
        const int blockLo[3] = {cell.i[0] & ~((1 << kBlockLog2) - 1), cell.i[1] & ~((1 << kBlockLog2) - 1),
                                cell.i[2] & ~((1 << kBlockLog2) - 1)};
        const int leafLo[3] = {cell.i[0] & ~(kLeafDim - 1), cell.i[1] & ~(kLeafDim - 1), cell.i[2] & ~(kLeafDim - 1)};
        ++steps;
        if (m.band.blockOutside(blockKeyOfVoxel(cell.i[0], cell.i[1], cell.i[2])))
          t = std::max(tProbe, regionExit(ray, blockLo, 1 << kBlockLog2));
        else if (m.band.leafOutside(leafKey))
          t = std::max(tProbe, regionExit(ray, leafLo, kLeafDim));
        else
          next = Next::Allocate, allocateKey = leafKey;
      } else {
        // Walk the leaf's cells (3D DDA) from the one holding the ray at tProbe. A cell's
        // segment is computed from its index alone, never from where the walk entered it, so
        // that its root does not depend on which cells were filled, and so skipped, before.
        int ci[3] = {cell.i[0], cell.i[1], cell.i[2]};
        int stepAxis[3];
        for (int k = 0; k < 3; ++k) stepAxis[k] = ray.dv[k] > 0.0 ? 1 : (ray.dv[k] < 0.0 ? -1 : 0);
        const int leafIndex[3] = {ci[0] >> kLeafLog2, ci[1] >> kLeafLog2, ci[2] >> kLeafLog2};
        while (next == Next::Continue) {
          if (t > tExit || steps >= stepLimit) {
            next = Next::Done;
            break;
          }
          ++steps;
          double tBoundary[3], t0 = tEnter;  // where the ray leaves the cell across each axis; enters it
          for (int k = 0; k < 3; ++k) {
            tBoundary[k] = std::numeric_limits<double>::infinity();
            if (stepAxis[k] == 0) continue;
            tBoundary[k] = (ci[k] + (stepAxis[k] > 0 ? 1 : 0) - ray.u0[k]) * ray.invDv[k];
            t0 = std::max(t0, (ci[k] + (stepAxis[k] > 0 ? 0 : 1) - ray.u0[k]) * ray.invDv[k]);
          }
          const double t1 = std::min({tBoundary[0], tBoundary[1], tBoundary[2], tExit});
          Cell c{{ci[0], ci[1], ci[2]}, {0.0, 0.0, 0.0}};
          if (t >= probeAfter && !m.cellFilled(c)) {
            // Far from the level, one exact proxy distance skips cells that filling would cost
            // several exact samples each: along the step |F - l| stays above 0 by f_P's slope
            // bound and the kernels' reach from p (SculptGrid::safeApproach). Near the level
            // the grid walk takes over. The step stops kSkipMarginVoxels short of the level,
            // so what it skips holds no root of the interpolant either (whose error is far
            // below that): the walk finds the same first root whether it skipped or visited
            // those cells.
            const Vec3 p = o + t * d;
            const double proxy = m.exact.sampleProxy(p, &hint).value;
            const double margin = kSkipMarginVoxels * m.lattice.h;
            const double gap = proxy - level;
            const double shrunk = gap > 0.0 ? std::max(0.0, gap - margin) : std::min(0.0, gap + margin);
            // f_P changes by at most its slope bound per unit of the step.
            const double slope = m.exact.meshDistance().slopeBound();
            double step = (std::abs(shrunk) - leaf->sculptBound) / slope;
            if (step < kApproachVoxels * m.lattice.h)
              step = std::max(step, m.sculpts.safeApproach(*leaf, p, shrunk / slope));
            if (step >= kApproachVoxels * m.lattice.h) {
              const int leafLo[3] = {leafIndex[0] * kLeafDim, leafIndex[1] * kLeafDim, leafIndex[2] * kLeafDim};
              t = std::max(nudge(t), std::min(t + step, nudge(regionExit(ray, leafLo, kLeafDim))));
              break;  // locate the ray again
            }
            probeAfter = t + kApproachVoxels * m.lattice.h;
          }
          CellCorners corners;
          std::uint64_t missing = 0;
          bool missingForQuery = false;
          const CellLookup found = m.lookupCell(c, false, corners, &hint, missing, missingForQuery);
          if (found == CellLookup::MissingLeaf) {
            next = Next::Allocate, allocateKey = missing, allocateForQuery = false;
            break;
          }
          // The served field along the segment, at depth s.
          const auto served = [&](double s) {
            const Vec3 u = ray.u0 + s * ray.dv;
            double frac[3];
            for (int k = 0; k < 3; ++k) frac[k] = std::clamp(u[k] - ci[k], 0.0, 1.0);
            return m.interpolate(corners, frac, o + s * d);
          };
          FieldSample s;
          if (found == CellLookup::Feature) {
            // The exact field serves this cell: eq. 9 within it.
            double tc = t0;
            if (sphereSegment(
                    tc, t1, [&](const Vec3& p) { return m.exact.sample(p, &hint); },
                    [&](const Vec3& p, const FieldSample& e) { return m.exact.levelDistanceBound(p, level, e); }, s))
              return hit(tc, s);
          } else if (corners.leaf->narrowLipschitz > 0.0) {
            // Exact narrow kernels on top of the interpolant: sphere tracing with the cell's
            // bound plus theirs.
            const double lipschitz = cellLipschitz(corners.corner, m.lattice.h, m.fixed) + corners.leaf->narrowLipschitz;
            double tc = t0;
            if (sphereSegment(
                    tc, t1, [&](const Vec3& p) { return served((p - o).dot(d)); },
                    [&](const Vec3&, const FieldSample& e) { return std::abs(e.value - level) / lipschitz; }, s))
              return hit(tc, s);
          } else {
            // The interpolant's root on [t, t1]: a sign change is refined; a segment whose end
            // values are too far from the level for the cell's slope bound to bring them there
            // holds none; otherwise halve it.
            const double lipschitz = cellLipschitz(corners.corner, m.lattice.h, m.fixed);
            struct Probe {
              double t;
              FieldSample s;
            };
            const auto probe = [&](double at) { return Probe{at, served(at)}; };
            Probe found0 = probe(t0), found1 = probe(t1);
            double hitT = -1.0;
            FieldSample hitS;
            const auto refine = [&](Probe a, Probe b) {
              double ga = a.s.value - level, gb = b.s.value - level;
              Probe best = std::abs(ga) <= std::abs(gb) ? a : b;
              int side = 0;
              for (int it = 0; it < kRefineIterations && std::abs(best.s.value - level) > tol; ++it) {
                // Illinois regula falsi: the secant, with the stale end's value halved.
                double tm = (a.t * gb - b.t * ga) / (gb - ga);
                if (!(tm > a.t && tm < b.t)) tm = 0.5 * (a.t + b.t);
                const Probe mid = probe(tm);
                const double gm = mid.s.value - level;
                if (std::abs(gm) < std::abs(best.s.value - level)) best = mid;
                if ((gm <= 0.0) == (ga <= 0.0)) {
                  a = mid, ga = gm;
                  if (side == -1) gb *= 0.5;
                  side = -1;
                } else {
                  b = mid, gb = gm;
                  if (side == 1) ga *= 0.5;
                  side = 1;
                }
                if (b.t - a.t <= 1e-12 * (1.0 + std::abs(b.t))) break;
              }
              hitT = best.t;
              hitS = best.s;
            };
            const auto search = [&](auto&& self, const Probe& a, const Probe& b, int depth) -> bool {
              const double ga = a.s.value - level, gb = b.s.value - level;
              if (std::abs(ga) <= tol) return hitT = a.t, hitS = a.s, true;
              if ((ga < 0.0) != (gb < 0.0) || std::abs(gb) <= tol) return refine(a, b), true;
              if (std::abs(ga) + std::abs(gb) > lipschitz * (b.t - a.t) * (1.0 + 1e-9) || depth >= kRootDepth) return false;
              const Probe mid = probe(0.5 * (a.t + b.t));
              return self(self, a, mid, depth + 1) || self(self, mid, b, depth + 1);
            };
            if (search(search, found0, found1, 0)) return hit(hitT, hitS);
          }
          // Next cell: across the nearest boundary.
          const int axis = tBoundary[0] <= tBoundary[1] ? (tBoundary[0] <= tBoundary[2] ? 0 : 2)
                                                        : (tBoundary[1] <= tBoundary[2] ? 1 : 2);
          t = t1;
          if (t1 >= tExit) {
            next = Next::Done;
            break;
          }
          ci[axis] += stepAxis[axis];
          if ((ci[axis] >> kLeafLog2) != leafIndex[axis]) break;  // left the leaf
        }
      }
    }
    if (next == Next::Done) break;
    if (next == Next::Allocate) m.ensureLeaf(allocateKey, allocateForQuery);
  }
  if (offLattice) {
    // Beyond the lattice's index range: the rest by sphere tracing.
    SphereTraceOptions rest = options;
    rest.tMax = tExit;
    return CanvasField::traceLevel(o, d, level, t, rest);
  }
  if (t < tExit && steps >= stepLimit) result.status = SphereTraceStatus::StepLimit;
  result.steps = static_cast<int>(std::min<std::int64_t>(steps, std::numeric_limits<int>::max()));
  Impl::ShardCounters& n = m.counters[m.shardOf()];
  n.traces.fetch_add(1, std::memory_order_relaxed);
  n.traceCells.fetch_add(static_cast<std::uint64_t>(steps), std::memory_order_relaxed);
  return result;
}

}  // namespace overcoat
