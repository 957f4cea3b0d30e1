// The cached field against the exact one, in the band, on every closed test mesh.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "cache/band_points.h"
#include "cache_fixtures.h"
#include "field/sphere_trace.h"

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
      INFO(name << ": p99 " << e.p99 << " max " << e.max << " voxels, flips " << e.flips);
      CHECK(e.p99 <= cache.toleranceVoxels());
      // Trilinear interpolation of a 1-Lipschitz field is never off by more than sqrt(3)/2 voxel.
      CHECK(e.max <= std::sqrt(3.0) / 2.0 + 1e-4);
      CHECK(e.flipsBeyondTolerance == 0);
    }
  }
}

TEST_CASE("without the feature test, sharp edges exceed the tolerance; with it they do not", "[cache][accuracy]") {
  const auto field = test::loadTestField("star.obj");
  FieldCacheOptions plain;
  plain.exactAtFeatures = false;
  FieldCache trilinearOnly(*field, plain);
  FieldCache guarded(*field);
  const double h = guarded.voxelSize();
  const BandPoints band = sampleBandPoints(*field, 0.0, 3.0 * h, 3000, 12);
  const ErrorSummary a = compare(trilinearOnly, band, 0.0), b = compare(guarded, band, 0.0);
  INFO("trilinear only: p99 " << a.p99 << " max " << a.max << "; guarded: p99 " << b.p99 << " max " << b.max);
  CHECK(a.max > 2.0 * guarded.toleranceVoxels());  // the star's concave edges
  CHECK(b.max <= guarded.toleranceVoxels());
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
  CHECK(e.p99 <= cache.toleranceVoxels());
  CHECK(e.flipsBeyondTolerance == 0);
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
