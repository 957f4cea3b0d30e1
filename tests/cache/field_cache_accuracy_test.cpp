// The cached field against the exact one, in the band, on every closed test mesh.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "cache/band_points.h"
#include "cache_fixtures.h"
#include "field/sphere_trace.h"
#include "mesh/mesh_validation.h"

#include <random>

using namespace overcoat;

namespace {

struct ErrorSummary {
  double p99 = 0.0, max = 0.0;       // voxels
  std::size_t flipsBeyondTolerance = 0;  // sign differs where |exact - level| > tolerance
  std::size_t flips = 0;
};

ErrorSummary compare(const FieldCache& cache, const BandPoints& band, double level) {
  std::vector<FieldSample> cached;
  cache.sampleBatch(band.pointsWorld, cached);
  const double h = cache.voxelSize();
  ErrorSummary e;
  std::vector<double> err;
  for (std::size_t i = 0; i < cached.size(); ++i) {
    const double exact = band.samples[i].value - level, c = cached[i].value - level;
    err.push_back(std::abs(c - exact) / h);
    if ((c < 0) != (exact < 0)) {
      ++e.flips;
      if (std::abs(exact) > cache.toleranceVoxels() * h) ++e.flipsBeyondTolerance;
    }
  }
  std::sort(err.begin(), err.end());
  e.p99 = err[err.size() * 99 / 100];
  e.max = err.back();
  return e;
}

}  // namespace

TEST_CASE("cached values agree with exact ones within the tolerance in the band", "[cache][accuracy]") {
  for (const std::string& name : test::closedTestMeshes()) {
    SECTION(name) {
      const auto field = test::loadTestField(name);
      FieldCache cache(*field);  // default voxel: 1/256 of the diagonal
      const double h = cache.voxelSize();
      const BandPoints band = sampleBandPoints(*field, 0.0, cache.bandHalfWidthVoxels() * h, 3000, 11);
      const ErrorSummary e = compare(cache, band, 0.0);
      WARN(name << ": p99 " << e.p99 << " max " << e.max << " voxels, flips " << e.flips << ", feature cells "
                << cache.stats().featureFallbacks);
      // Observed (3000 points, seed 11): p99 0.002-0.02 voxel, max 0.014-0.033 on the smooth
      // meshes; the star's max is 0.15 at concave edges whose crease no cell corner sees
      // (cellIsSmooth: "a feature that all eight corners miss goes unseen").
      CHECK(e.p99 <= cache.toleranceVoxels());
      CHECK(e.max <= (name == "star.obj" ? 4.0 : 2.0) * cache.toleranceVoxels());
      CHECK(e.flipsBeyondTolerance == 0);
    }
  }
}

TEST_CASE("without the feature test, sharp edges exceed the tolerance, with it they do not", "[cache][accuracy]") {
  const auto field = test::loadTestField("star.obj");
  FieldCacheOptions plain;
  plain.exactAtFeatures = false;
  FieldCache trilinearOnly(*field, plain);
  FieldCache guarded(*field);
  const double h = guarded.voxelSize();
  const BandPoints band = sampleBandPoints(*field, 0.0, 3.0 * h, 3000, 12);
  const ErrorSummary a = compare(trilinearOnly, band, 0.0), b = compare(guarded, band, 0.0);
  INFO("trilinear only: p99 " << a.p99 << " max " << a.max << "; guarded: p99 " << b.p99 << " max " << b.max);
  // Observed: trilinear only p99 0.054 max 0.233; guarded p99 0.021 max 0.116 voxel. The
  // guarded max exceeds the tolerance (creases no corner sees), but is half the unguarded one.
  CHECK(a.max > 2.0 * guarded.toleranceVoxels());  // the star's concave edges
  CHECK(b.p99 <= guarded.toleranceVoxels());
  CHECK(b.max <= 0.6 * a.max);
  CHECK(b.max <= 4.0 * guarded.toleranceVoxels());
  CHECK(guarded.stats().featureFallbacks > 0);
  CHECK(trilinearOnly.stats().featureFallbacks == 0);
}

TEST_CASE("the cached band around a non-zero level is as accurate", "[cache][accuracy]") {
  const auto field = test::loadTestField("torus.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 128));
  const double h = cache.voxelSize(), level = 4.0 * h;
  cache.setActiveLevels({level});
  const BandPoints band = sampleBandPoints(*field, level, 3.0 * h, 2000, 13);
  const ErrorSummary e = compare(cache, band, level);
  INFO("p99 " << e.p99 << " max " << e.max << " voxels");
  CHECK(e.p99 <= cache.toleranceVoxels());
  CHECK(e.max <= 2.0 * cache.toleranceVoxels());
  CHECK(e.flipsBeyondTolerance == 0);
  // Every point lies in the band: none is answered exactly for lying outside it.
  CHECK(cache.stats().exactFallbacks == 0);
}

TEST_CASE("the cached gradient is the gradient of the cached value", "[cache][accuracy]") {
  const auto field = test::loadTestField("sphere.obj");
  FieldCache cache(*field);
  const double h = cache.voxelSize();
  const BandPoints band = sampleBandPoints(*field, 0.0, 2.0 * h, 300, 14);
  std::size_t checked = 0;
  for (const Vec3& p : band.pointsWorld) {
    cache.sample(p);  // fills p's leaves
    if (!cache.isCached(p)) continue;
    // Central differences inside p's cell (steps far below a voxel rarely leave it).
    const double d = 1e-4 * h;
    Vec3 fd;
    bool sameCell = true;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = Vec3::Unit(k) * d;
      const Vec3 o = cache.voxelOriginWorld();
      sameCell = sameCell && std::floor((p + e - o)[k] / h) == std::floor((p - e - o)[k] / h);
      fd[k] = (cache.sample(p + e).value - cache.sample(p - e).value) / (2 * d);
    }
    if (!sameCell) continue;
    ++checked;
    CHECK((cache.sample(p).gradient - fd).norm() <= 1e-5);
    CHECK(cache.sample(p).gradient.norm() == Approx(1.0).margin(0.05));
  }
  CHECK(checked > 250);
}

TEST_CASE("sphere tracing the cache never steps over a crossing of the cached field", "[cache][accuracy]") {
  const auto field = test::loadTestField("torus.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 128));
  const double h = cache.voxelSize();
  const Aabb box = field->bounds();
  std::mt19937_64 rng(15);
  std::normal_distribution<double> g(0.0, 1.0);
  int hits = 0;
  for (int r = 0; r < 60; ++r) {
    const Vec3 dir = Vec3(g(rng), g(rng), g(rng)).normalized();
    const Vec3 origin = box.center() - 2.0 * box.diagonal() * dir + 0.2 * box.diagonal() * Vec3(g(rng), g(rng), 0.0);
    SphereTraceOptions o;
    o.hitTolerance = 1e-4 * h;
    const SphereTraceResult t = sphereTrace(cache, origin, dir, 0.0, 0.0, o);
    const SphereTraceResult e = sphereTrace(*field, origin, dir, 0.0, 0.0, o);
    INFO("ray " << r << ": cache status " << int(t.status) << " after " << t.steps << " steps, exact " << int(e.status));
    CHECK(t.hit() == e.hit());
    if (!t.hit() || !e.hit()) continue;
    ++hits;
    // The cached crossing is the first crossing of the cached field along the ray (dense
    // march before it finds no sign change), and close to the exact one.
    for (double s = 0.0; s < t.t - 0.01 * h; s += 0.25 * h) CHECK(cache.sample(origin + s * dir).value > 0.0);
    CHECK(std::abs(t.t - e.t) <= 0.1 * h);
  }
  CHECK(hits > 20);
}

namespace {

// The frontmost crossing of `level` by the exact field along the ray, by brute force: steps
// of |f - level| (safe: unsculpted, f is 1-Lipschitz) far from it, a scan every 0.01 voxel
// within a voxel of it, and bisection of the first sign change. Negative: none before tMax.
double bruteForceCrossing(const ProxyField& field, const Vec3& o, const Vec3& d, double level, double h, double tMax) {
  double t = 0.0;
  double g = field.sample(o).value - level;
  if (g == 0.0) return 0.0;
  while (t < tMax) {
    const double step = std::abs(g) > h ? std::abs(g) - 0.5 * h : 0.01 * h;
    const double tn = t + step;
    const double gn = field.sample(o + tn * d).value - level;
    if ((gn < 0.0) != (g < 0.0) || gn == 0.0) {
      double a = t, b = tn, ga = g;
      for (int it = 0; it < 60 && b - a > 1e-9 * h; ++it) {
        const double m = 0.5 * (a + b), gm = field.sample(o + m * d).value - level;
        if ((gm < 0.0) == (ga < 0.0)) a = m, ga = gm;
        else b = m;
      }
      return 0.5 * (a + b);
    }
    t = tn;
    g = gn;
  }
  return -1.0;
}

}  // namespace

TEST_CASE("traceLevel finds the exact field's front crossing within the tolerance", "[cache][accuracy][trace]") {
  for (const char* name : {"sphere.obj", "torus.obj"}) {
    SECTION(name) {
      const auto field = test::loadTestField(name);
      FieldCache cache(*field, test::optionsAcross(*field, 128));
      const double h = cache.voxelSize();
      const Aabb box = field->bounds();
      std::mt19937_64 rng(16);
      std::normal_distribution<double> g(0.0, 1.0);
      for (const double levelVoxels : {0.0, 2.0, -1.0}) {
        const double level = levelVoxels * h;
        std::vector<double> err;
        std::size_t hits = 0, misses = 0, disagree = 0;
        double normalErr = 0.0;
        for (int r = 0; r < 80; ++r) {
          // From a random point outside towards the centre, a little off it.
          const Vec3 from = box.center() + box.diagonal() * Vec3(g(rng), g(rng), g(rng)).normalized();
          const Vec3 to = box.center() + 0.15 * box.diagonal() * Vec3(g(rng), g(rng), g(rng));
          const Vec3 dir = (to - from).normalized();
          SphereTraceOptions o;
          o.hitTolerance = 1e-6 * h;
          const SphereTraceResult t = cache.traceLevel(from, dir, level, 0.0, o);
          const double exact = bruteForceCrossing(*field, from, dir, level, h, 2.0 * box.diagonal());
          if (t.hit() != (exact >= 0.0)) {
            ++disagree;
            WARN(name << " level " << levelVoxels << ": cache " << (t.hit() ? "hit" : "missed") << " at " << t.t
                      << ", brute force " << exact);
            continue;
          }
          if (!t.hit()) {
            ++misses;
            continue;
          }
          ++hits;
          // Along the ray the crossing moves by the value error over the slope |grad f . d|,
          // unbounded for grazing rays: compared where the ray meets the surface at 30
          // degrees or more; everywhere, the exact field at the cached hit is within the
          // tolerance of the level.
          const FieldSample at = field->sample(from + exact * dir);
          const double slope = std::abs(at.gradient.normalized().dot(dir));
          if (slope >= 0.5) err.push_back(std::abs(t.t - exact) / h);
          normalErr = std::max(normalErr, std::abs(field->sample(from + t.t * dir).value - level) / h);
          CHECK(std::abs(t.sample.value - level) <= 1e-5 * h);
        }
        std::sort(err.begin(), err.end());
        REQUIRE(!err.empty());
        WARN(name << " level " << levelVoxels << " voxels: " << hits << " hits, " << misses << " misses; |t - t_exact| p50 "
                  << err[err.size() / 2] << " max " << err.back() << " voxels (" << err.size()
                  << " rays at 30 degrees or more); |f_exact(hit) - level| max " << normalErr << " voxels");
        CHECK(disagree == 0);
        CHECK(hits > 40);
        CHECK(err.size() > 30);
        CHECK(err.back() <= cache.toleranceVoxels());
        CHECK(normalErr <= cache.toleranceVoxels());
      }
      CHECK(cache.stats().traces > 0);
      CHECK(cache.stats().traceCells > cache.stats().traces);
    }
  }
}

TEST_CASE("traceLevel misses what it should and reports the front crossing of close surfaces",
          "[cache][accuracy][trace]") {
  SECTION("a ray beside the sphere, and one leaving it, miss") {
    const auto field = test::loadTestField("sphere.obj");
    FieldCache cache(*field, test::optionsAcross(*field, 128));
    const double h = cache.voxelSize();
    const Vec3 c = field->bounds().center();
    const SphereTraceResult beside = cache.traceLevel(c + Vec3(-3.0, 1.0 + 2.0 * h, 0.0), Vec3::UnitX(), 0.0, 0.0, {});
    CHECK(!beside.hit());
    const SphereTraceResult away = cache.traceLevel(c + Vec3(2.0, 0.0, 0.0), Vec3::UnitX(), 0.0, 0.0, {});
    CHECK(!away.hit());
    // The +2 voxel level reaches beyond the ray passing at 1 + 1.5 voxels: a hit there.
    CHECK(cache.traceLevel(c + Vec3(-3.0, 1.0 + 1.5 * h, 0.0), Vec3::UnitX(), 2.0 * h, 0.0, {}).hit());
  }
  SECTION("a grazing ray reports where it enters, not where it leaves") {
    const auto field = test::loadTestField("sphere.obj");
    FieldCache cache(*field, test::optionsAcross(*field, 128));
    const double h = cache.voxelSize();
    const Vec3 c = field->bounds().center();
    for (const double depth : {0.3, 0.6, 1.0}) {
      // Passing depth voxels inside the surface at its closest: a chord of 2 sqrt(2 depth h).
      const Vec3 from = c + Vec3(-3.0, 1.0 - depth * h, 0.0);
      const Vec3 dir = Vec3(1.0, 0.0, 0.0);
      const double exact = bruteForceCrossing(*field, from, dir, 0.0, h, 6.0);
      // Where it leaves: the entry of the reversed ray.
      const double exit = 6.0 - bruteForceCrossing(*field, from + 6.0 * dir, -dir, 0.0, h, 6.0);
      SphereTraceOptions o;
      o.hitTolerance = 1e-6 * h;
      const SphereTraceResult t = cache.traceLevel(from, dir, 0.0, 0.0, o);
      INFO("depth " << depth << " voxels: cache " << t.t << ", exact entry " << exact << ", exit " << exit);
      REQUIRE(exact > 0.0);
      REQUIRE(t.hit());
      CHECK(t.t < 0.5 * (exact + exit));  // the front half of the chord
      CHECK(std::abs(t.t - exact) <= 0.1 * (exit - exact) + cache.toleranceVoxels() * h);
    }
  }
  SECTION("a thin slab reports its near face") {
    TriangleMesh slab = test::loadTestMesh("box.obj");
    Mat4 squash = Mat4::Identity();
    squash(2, 2) = 0.02;  // [-1,1]^2 x [-0.02, 0.02]: about 1.8 voxels thick
    transformMesh(slab, squash);
    prepareProxyMesh(slab);
    const ProxyField field(slab);
    FieldCache cache(field, test::optionsAcross(field, 128));
    const double h = cache.voxelSize();
    REQUIRE(0.04 / h < 2.0);
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    for (int r = 0; r < 40; ++r) {
      const bool fromAbove = r % 2 == 0;
      const Vec3 target(u(rng), u(rng), 0.0);
      const Vec3 from = target + Vec3(u(rng), u(rng), fromAbove ? 1.0 : -1.0);
      const Vec3 dir = (target - from).normalized();
      SphereTraceOptions o;
      o.hitTolerance = 1e-6 * h;
      const SphereTraceResult t = cache.traceLevel(from, dir, 0.0, 0.0, o);
      const double exact = bruteForceCrossing(field, from, dir, 0.0, h, 4.0);
      const double nearFace = (std::abs(from.z()) - 0.02) / std::abs(dir.z());
      INFO("ray " << r << ": cache " << t.t << ", exact " << exact << ", near face at " << nearFace);
      REQUIRE(t.hit());
      CHECK(std::abs(exact - nearFace) <= 1e-6);
      CHECK(std::abs(t.t - exact) <= cache.toleranceVoxels() * h);
    }
  }
}
