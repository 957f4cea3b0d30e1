// The lazy fill: what gets filled, when, and what is answered exactly instead.

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "cache/band_points.h"
#include "cache_fixtures.h"
#include "util/error.h"

using namespace overcoat;

TEST_CASE("a query far from every band fills nothing and is answered exactly", "[cache][fill]") {
  const auto field = test::loadTestField("sphere.obj");
  FieldCache cache(*field);
  const Aabb box = field->bounds();
  const std::vector<Vec3> far = {box.center() + Vec3(10.0, 0.0, 0.0) * box.diagonal(),
                                 box.hi + Vec3::Constant(0.5 * box.diagonal()), box.center()};
  for (const Vec3& p : far) {
    const FieldSample cached = cache.sample(p);
    const FieldSample exact = field->sample(p);
    CHECK(cached.value == exact.value);
    CHECK(cached.gradient == exact.gradient);
  }
  std::vector<FieldSample> batch;
  cache.sampleBatch(far, batch);
  for (std::size_t i = 0; i < far.size(); ++i) CHECK(batch[i].value == field->sample(far[i]).value);

  const FieldCacheStats s = cache.stats();
  CHECK(s.leavesFilled == 0);
  CHECK(s.leavesResident == 0);
  CHECK(s.exactFallbacks == 2 * far.size());
  CHECK(s.hits == 0);
  CHECK(s.misses == 0);
  CHECK(cache.residentLeaves().empty());
  CHECK(s.leafBytes == 0);
}

TEST_CASE("a query in the band fills only the leaves its cell touches, then hits", "[cache][fill]") {
  const auto field = test::loadTestField("torus.obj");
  FieldCache cache(*field);
  const double h = cache.voxelSize();
  const Vec3 p = test::surfacePoint(*field, 17);

  const FieldSample first = cache.sample(p);
  FieldCacheStats s = cache.stats();
  CHECK(s.misses + s.featureFallbacks == 1);
  CHECK(s.leavesFilled >= 1);
  CHECK(s.leavesFilled <= 8);
  for (const CachedLeaf& leaf : cache.residentLeaves(false)) CHECK(test::leafHoldsCornerOf(cache, leaf, p));
  CHECK(std::abs(first.value - field->sample(p).value) <= 0.5 * h);

  const std::uint64_t filled = s.leavesFilled;
  const bool feature = s.featureFallbacks == 1;  // p's cell judged non-linear: answered exactly
  const FieldSample again = cache.sample(p);
  s = cache.stats();
  CHECK(again.value == first.value);
  CHECK(s.leavesFilled == filled);
  CHECK(s.hits == (feature ? 0 : 1));
  CHECK(s.featureFallbacks == (feature ? 2 : 0));
  CHECK(cache.isCached(p) == !feature);
}

TEST_CASE("a batch fills exactly the band leaves its points need", "[cache][fill]") {
  const auto field = test::loadTestField("star.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 128));
  const double h = cache.voxelSize();
  // A short "stroke" along the surface: points near a few neighbouring triangles.
  std::vector<Vec3> points;
  for (std::size_t t = 0; t < 6; ++t)
    for (int k = 0; k < 5; ++k) points.push_back(test::surfacePoint(*field, t) + Vec3(0.3 * k, -0.2 * k, 0.1 * k) * h);
  std::vector<FieldSample> out;
  cache.sampleBatch(points, out);

  const std::vector<CachedLeaf> leaves = cache.residentLeaves(false);
  REQUIRE(!leaves.empty());
  for (const CachedLeaf& leaf : leaves) {
    bool needed = false;
    for (const Vec3& p : points) needed = needed || test::leafHoldsCornerOf(cache, leaf, p);
    CHECK(needed);
  }
  // Every point that the cache serves by interpolation has all its corners resident.
  const FieldCacheStats s = cache.stats();
  CHECK(s.exactFallbacks == 0);
  CHECK(s.misses + s.featureFallbacks == points.size());
  CHECK(s.leavesFilled == leaves.size());
}

TEST_CASE("leaves are filled only near an active level; far points are answered exactly", "[cache][fill]") {
  const auto field = test::loadTestField("box.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 64));
  const double h = cache.voxelSize();
  const double band = cache.bandHalfWidthVoxels();
  // Uniform points over twice the box: most are far from the surface.
  std::vector<Vec3> points;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Aabb box = field->bounds().scaled(4.0);
  for (int i = 0; i < 3000; ++i) points.push_back(box.lo + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(box.extent()));
  std::vector<FieldSample> out;
  cache.sampleBatch(points, out);

  // Unsculpted, the field is 1-Lipschitz: a filled leaf's centre must be within the fill
  // test's reach of the zero level.
  const double reach = (3.5 * std::sqrt(3.0) + band + std::sqrt(3.0)) * h;
  for (const CachedLeaf& leaf : cache.residentLeaves(false))
    CHECK(std::abs(field->sample(leaf.voxelCentresWorld.center()).value) <= reach);
  // A point whose cell's leaves all lie beyond the reach (their centres are within 4.5
  // sqrt(3) voxels of it) gets the exact answer, bit for bit.
  std::size_t far = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const FieldSample exact = field->sample(points[i]);
    if (std::abs(exact.value) > reach + 4.5 * std::sqrt(3.0) * h + 1e-9) {
      ++far;
      CHECK(out[i].value == exact.value);
    } else if (std::abs(exact.value) <= band * h) {
      CHECK(std::abs(out[i].value - exact.value) <= 0.5 * h);
    }
  }
  CHECK(far > 1000);
  const FieldCacheStats s = cache.stats();
  CHECK(s.exactFallbacks >= far);
  CHECK(s.leavesRejected > 0);
}

TEST_CASE("changing the active levels keeps the leaves still needed and releases the rest", "[cache][fill]") {
  const auto field = test::loadTestField("sphere.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 128));
  const double h = cache.voxelSize();
  const Vec3 onSurface = test::surfacePoint(*field, 3);
  const Vec3 normal = field->sample(onSurface).gradient.normalized();
  const std::vector<Vec3> stroke = {onSurface, onSurface + 0.5 * h * normal, onSurface - 0.5 * h * normal};
  std::vector<FieldSample> out;
  cache.sampleBatch(stroke, out);
  const std::vector<CachedLeaf> before = cache.residentLeaves(true);
  REQUIRE(!before.empty());

  // Adding a level keeps every leaf, untouched.
  cache.setActiveLevels({0.0, 5.0 * h});
  std::vector<CachedLeaf> after = cache.residentLeaves(true);
  CHECK(after.size() == before.size());
  CHECK(cache.stats().leavesReleased == 0);
  for (const CachedLeaf& a : after) {
    bool same = false;
    for (const CachedLeaf& b : before) same = same || (a.fillSerial == b.fillSerial && a.values == b.values);
    CHECK(same);
  }
  CHECK(cache.activeLevels() == std::vector<double>{0.0, 5.0 * h});

  // A level 20 voxels out needs none of them: released; the surface is now answered exactly.
  const double far = 20.0 * h;
  cache.setActiveLevels({far});
  CHECK(cache.residentLeaves(false).empty());
  CHECK(cache.stats().leavesReleased == before.size());
  CHECK(cache.sample(onSurface).value == field->sample(onSurface).value);
  CHECK(cache.stats().leavesFilled == before.size());
  // ... and the new level's band is cached.
  const Vec3 onFar = onSurface + far * normal;
  const FieldSample s = cache.sample(onFar);
  CHECK(cache.stats().leavesFilled > before.size());
  CHECK(std::abs(s.value - field->sample(onFar).value) <= 0.05 * h);

  // No level: nothing is cached.
  cache.setActiveLevels({});
  CHECK(cache.residentLeaves(false).empty());
  CHECK(cache.sample(onFar).value == field->sample(onFar).value);
}

TEST_CASE("fillBands fills the whole band, and stops when asked to", "[cache][fill]") {
  const auto field = test::loadTestField("torus.obj");
  FieldCache whole(*field, test::optionsAcross(*field, 64));
  std::size_t waves = 0;
  const std::size_t n = whole.fillBands(field->meshDistance().mesh().vertices, [&](std::size_t) { return ++waves > 0; });
  CHECK(n == whole.stats().leavesResident);
  CHECK(waves > 2);
  // Every band point is now served without a fill.
  const double h = whole.voxelSize();
  const BandPoints band = sampleBandPoints(*field, 0.0, 3.0 * h, 500, 4);
  std::vector<FieldSample> out;
  whole.sampleBatch(band.pointsWorld, out);
  CHECK(whole.stats().leavesFilled == n);
  CHECK(whole.stats().misses == 0);

  FieldCache cancelled(*field, test::optionsAcross(*field, 64));
  const std::size_t first = cancelled.fillBands(field->meshDistance().mesh().vertices, [](std::size_t) { return false; });
  CHECK(first < n);
  CHECK(first == cancelled.stats().leavesResident);
}

TEST_CASE("bad cache options and levels are rejected", "[cache][fill]") {
  const auto field = test::loadTestField("sphere.obj");
  const auto bad = [&](auto set) {
    FieldCacheOptions o;
    set(o);
    CHECK_THROWS_AS(FieldCache(*field, o), ArgumentError);
  };
  bad([](FieldCacheOptions& o) { o.voxelSize = std::numeric_limits<double>::quiet_NaN(); });
  bad([](FieldCacheOptions& o) { o.voxelSize = std::numeric_limits<double>::infinity(); });
  bad([](FieldCacheOptions& o) { o.voxelSize = 1e-9; });  // far more than 2^20 voxels across
  bad([](FieldCacheOptions& o) { o.bandHalfWidthVoxels = 0.0; });
  bad([](FieldCacheOptions& o) { o.bandHalfWidthVoxels = -2.0; });
  bad([](FieldCacheOptions& o) { o.toleranceVoxels = 0.0; });
  bad([](FieldCacheOptions& o) { o.toleranceVoxels = std::numeric_limits<double>::quiet_NaN(); });
  bad([](FieldCacheOptions& o) { o.memoryCapBytes = 0; });

  FieldCache cache(*field);
  CHECK(cache.voxelSize() == Approx(field->meshDistance().bounds().diagonal() / 256.0));
  CHECK(cache.toleranceVoxels() == 0.05);
  CHECK_THROWS_AS(cache.setActiveLevels({0.0, std::numeric_limits<double>::quiet_NaN()}), ArgumentError);
  CHECK(cache.activeLevels() == std::vector<double>{0.0});
}
