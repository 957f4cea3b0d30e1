// The lazy fill: which voxels get filled, when, with what, and what is answered exactly instead.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <set>

#include "cache/band_points.h"
#include "cache_fixtures.h"
#include "util/error.h"

using namespace overcoat;

namespace {

constexpr double kSqrt3 = 1.7320508075688772;

// Voxel index (i,j,k) of a world position that is a voxel centre.
std::array<int, 3> voxelIndexOf(const FieldCache& cache, const Vec3& pWorld) {
  const Vec3 u = (pWorld - cache.voxelOriginWorld()) / cache.voxelSize();
  return {int(std::lround(u.x())), int(std::lround(u.y())), int(std::lround(u.z()))};
}

// Calls visit(voxel index, centre, value) for every filled voxel of the leaves.
template <typename Visit>
void forEachFilledVoxel(const FieldCache& cache, const std::vector<CachedLeaf>& leaves, Visit&& visit) {
  const double h = cache.voxelSize();
  for (const CachedLeaf& leaf : leaves)
    for (int o = 0; o < 512; ++o) {
      if (std::isnan(leaf.values[o])) continue;
      const int i = o >> 6, j = (o >> 3) & 7, k = o & 7;
      const std::array<int, 3> index = {leaf.originIndex[0] + i, leaf.originIndex[1] + j, leaf.originIndex[2] + k};
      visit(index, Vec3(leaf.voxelCentresWorld.lo + h * Vec3(i, j, k)), leaf.values[o]);
    }
}

// The eight corner voxels of the trilinear cell holding pWorld.
std::set<std::array<int, 3>> cellCorners(const FieldCache& cache, const Vec3& pWorld) {
  const Vec3 u = (pWorld - cache.voxelOriginWorld()) / cache.voxelSize();
  std::set<std::array<int, 3>> out;
  for (int n = 0; n < 8; ++n)
    out.insert({int(std::floor(u.x())) + (n >> 2), int(std::floor(u.y())) + ((n >> 1) & 1), int(std::floor(u.z())) + (n & 1)});
  return out;
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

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
    CHECK(!cache.isCached(p));
  }
  std::vector<FieldSample> batch;
  cache.sampleBatch(far, batch);
  for (std::size_t i = 0; i < far.size(); ++i) CHECK(batch[i].value == field->sample(far[i]).value);

  const FieldCacheStats s = cache.stats();
  CHECK(s.voxelsFilled == 0);
  CHECK(s.leavesAllocated == 0);
  CHECK(s.leavesResident == 0);
  CHECK(s.exactFallbacks == 2 * far.size());
  CHECK(s.hits == 0);
  CHECK(s.misses == 0);
  CHECK(s.hitRate() == 0.0);
  CHECK(cache.residentLeaves().empty());
  CHECK(s.leafBytes == 0);
}

TEST_CASE("a query in the band fills only the voxels of its cell, then hits", "[cache][fill]") {
  const auto field = test::loadTestField("torus.obj");
  FieldCache cache(*field);
  const double h = cache.voxelSize();
  // Surface points whose cells lie inside one leaf (no corner on a leaf's last layer) and on
  // a leaf's corner (the cell's corners in eight leaves).
  const Vec3 p = test::surfacePoint(*field, 17);

  const FieldSample first = cache.sample(p);
  FieldCacheStats s = cache.stats();
  CHECK(s.misses + s.featureFallbacks == 1);
  CHECK(s.voxelsFilled == 8);
  // The filled voxels are exactly the corners of p's cell, in the leaves holding them.
  const std::vector<CachedLeaf> leaves = cache.residentLeaves(true);
  CHECK(leaves.size() == s.leavesResident);
  CHECK(s.leavesAllocated == leaves.size());
  int filled = 0;
  for (const CachedLeaf& leaf : leaves) {
    CHECK(test::leafHoldsCornerOf(cache, leaf, p));
    filled += leaf.filledVoxels;
  }
  CHECK(filled == 8);
  std::set<std::array<int, 3>> got;
  forEachFilledVoxel(cache, leaves, [&](const std::array<int, 3>& index, const Vec3&, float) { got.insert(index); });
  CHECK(got == cellCorners(cache, p));
  CHECK(std::abs(first.value - field->sample(p).value) <= cache.toleranceVoxels() * h);

  const bool feature = s.featureFallbacks == 1;  // p's cell judged non-smooth: answered exactly
  const FieldSample again = cache.sample(p);
  s = cache.stats();
  CHECK(again.value == first.value);
  CHECK(again.gradient == first.gradient);
  CHECK(s.voxelsFilled == 8);
  CHECK(s.hits == (feature ? 0 : 1));
  CHECK(s.featureFallbacks == (feature ? 2 : 0));
  CHECK(cache.isCached(p) == !feature);

  // A point in the same cell fills nothing more either.
  const Vec3 u = (p - cache.voxelOriginWorld()) / h;
  const Vec3 sameCell = cache.voxelOriginWorld() + h * Vec3(std::floor(u.x()) + 0.5, std::floor(u.y()) + 0.25, std::floor(u.z()) + 0.75);
  cache.sample(sameCell);
  CHECK(cache.stats().voxelsFilled == 8);
  // A point one cell over fills the four voxels of the new face only.
  cache.sample(sameCell + Vec3(h, 0.0, 0.0));
  CHECK(cache.stats().voxelsFilled == 12);
}

TEST_CASE("a band query whose cell spans several leaves is served from the grid the first time", "[cache][fill]") {
  // A cell whose lower corner is a leaf's last voxel along one axis has its corners in two
  // leaves; along two axes, in four; along all three, in eight.
  const auto field = test::loadTestField("sphere.obj");
  const Vec3 c = field->bounds().center();
  for (const int axes : {1, 2, 3}) {
    FieldCache cache(*field, test::optionsAcross(*field, 128));
    const double h = cache.voxelSize();
    // A point on the sphere whose cell is such a cell (directions on a Fibonacci spiral).
    Vec3 p = Vec3::Zero();
    bool found = false;
    for (int n = 0; n < 200000 && !found; ++n) {
      const double z = 1.0 - 2.0 * (n + 0.5) / 200000.0, r = std::sqrt(1.0 - z * z), a = 2.39996322972865332 * n;
      p = c + Vec3(r * std::cos(a), r * std::sin(a), z);
      const Vec3 u = (p - cache.voxelOriginWorld()) / h;
      int last = 0;
      for (int k = 0; k < 3; ++k) last += (int(std::floor(u[k])) & 7) == 7 ? 1 : 0;
      found = last == axes && std::abs(field->sample(p).value) < h;
    }
    REQUIRE(found);
    const FieldSample first = cache.sample(p);
    const FieldCacheStats s = cache.stats();
    INFO((1 << axes) << " leaves: " << s.leavesAllocated << " allocated, " << s.voxelsFilled << " voxels filled, "
                     << s.exactFallbacks << " exact answers");
    CHECK(s.leavesAllocated == std::uint64_t(1 << axes));
    CHECK(s.voxelsFilled == 8);
    CHECK(s.exactFallbacks == 0);
    CHECK(s.misses + s.featureFallbacks == 1);
    // The same query again: the same answer.
    const FieldSample again = cache.sample(p);
    CHECK(again.value == first.value);
    CHECK(again.gradient == first.gradient);
  }
}

TEST_CASE("filled voxels hold the exact field at their centres", "[cache][fill]") {
  for (const char* name : {"star.obj", "torus.obj"}) {
    SECTION(name) {
      const auto field = test::loadTestField(name);
      FieldCache cache(*field, test::optionsAcross(*field, 64));
      const double h = cache.voxelSize();
      // Some voxels by queries, whole leaves by fillBands.
      const BandPoints band = sampleBandPoints(*field, 0.0, 2.0 * h, 200, 3);
      std::vector<FieldSample> out;
      cache.sampleBatch(band.pointsWorld, out);
      test::fillBandsForWaves(cache, {test::surfacePoint(*field, 0)}, 3);
      std::size_t checked = 0;
      double worst = 0.0;
      forEachFilledVoxel(cache, cache.residentLeaves(true), [&](const std::array<int, 3>& index, const Vec3& centre, float v) {
        CHECK(voxelIndexOf(cache, centre) == index);
        const double e = std::abs(double(v) - field->sample(centre).value) / h;
        worst = std::max(worst, e);
        ++checked;
      });
      INFO(name << ": " << checked << " voxels, largest |stored - exact| " << worst << " voxel");
      CHECK(checked > 10000);
      CHECK(worst <= 1e-4);
      CHECK(cache.stats().voxelsFilled == checked);  // nothing evicted: every fill is still there
    }
  }
}

TEST_CASE("leaves outside every band are rejected and points there are answered exactly", "[cache][fill]") {
  const auto field = test::loadTestField("box.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 64));
  const double h = cache.voxelSize();
  const double band = cache.bandHalfWidthVoxels();
  // Uniform points over four times the box: most are far from the surface.
  std::vector<Vec3> points;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Aabb box = field->bounds().scaled(4.0);
  for (int i = 0; i < 3000; ++i) points.push_back(box.lo + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(box.extent()));
  std::vector<FieldSample> out;
  cache.sampleBatch(points, out);

  // A leaf is kept when |f| at its region's centre is within (band + sqrt 3) voxels plus the
  // region's half diagonal (4 sqrt 3) of the level; the leaves a kept leaf's cells reach into
  // are allocated too (a neighbour, its centre up to 8 sqrt 3 further). Unsculpted, f is
  // 1-Lipschitz: every filled voxel lies within (band + 18 sqrt 3) voxels of the level.
  const double voxelReach = (band + 18.0 * kSqrt3) * h;
  double largest = 0.0;
  forEachFilledVoxel(cache, cache.residentLeaves(true), [&](const std::array<int, 3>&, const Vec3&, float v) {
    largest = std::max(largest, std::abs(double(v)));
  });
  INFO("largest |f| at a filled voxel " << largest / h << " voxels");
  CHECK(largest <= voxelReach);
  // A point further than the reach of every leaf that can serve it gets the exact answer,
  // bit for bit.
  const double pointReach = (band + 17.0 * kSqrt3) * h;
  std::size_t far = 0, near = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const FieldSample exact = field->sample(points[i]);
    if (std::abs(exact.value) > pointReach) {
      ++far;
      CHECK(out[i].value == exact.value);
      CHECK(out[i].gradient == exact.gradient);
    } else if (std::abs(exact.value) <= band * h) {
      ++near;
      CHECK(std::abs(out[i].value - exact.value) <= 2.0 * cache.toleranceVoxels() * h);
    }
  }
  CHECK(far > 1000);
  CHECK(near > 10);
  const FieldCacheStats s = cache.stats();
  CHECK(s.exactFallbacks >= far);
  CHECK(s.leavesRejected > 0);
  CHECK(s.leavesResident < s.leavesRejected + s.leavesResident);
}

TEST_CASE("changing the active levels keeps the filled voxels", "[cache][fill]") {
  const auto field = test::loadTestField("sphere.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 128));
  const double h = cache.voxelSize();
  const Vec3 onSurface = test::surfacePoint(*field, 3);
  const Vec3 normal = field->sample(onSurface).gradient.normalized();
  const std::vector<Vec3> stroke = {onSurface, onSurface + 0.5 * h * normal, onSurface - 0.5 * h * normal};
  std::vector<FieldSample> first;
  cache.sampleBatch(stroke, first);
  const std::vector<CachedLeaf> before = cache.residentLeaves(true);
  REQUIRE(!before.empty());
  const std::uint64_t filled = cache.stats().voxelsFilled;
  REQUIRE(filled >= 8);

  const auto unchanged = [&] {
    const std::vector<CachedLeaf> after = cache.residentLeaves(true);
    CHECK(after.size() == before.size());
    std::map<std::uint64_t, const CachedLeaf*> bySerial;
    for (const CachedLeaf& a : after) bySerial[a.serial] = &a;
    for (const CachedLeaf& b : before) {
      const auto it = bySerial.find(b.serial);
      REQUIRE(it != bySerial.end());
      CHECK(it->second->originIndex == b.originIndex);
      CHECK(it->second->filledVoxels == b.filledVoxels);
      CHECK(sameBits(it->second->values, b.values));
    }
  };

  // Adding a level keeps every voxel, untouched.
  cache.setActiveLevels({5.0 * h, 0.0});
  unchanged();
  CHECK(cache.activeLevels() == std::vector<double>{0.0, 5.0 * h});  // sorted

  // A level 20 voxels out: the voxels stay, but the stroke now lies outside every band and is
  // answered by the exact field, as a fresh cache would answer it (answers never depend on
  // what was asked before).
  const double far = 20.0 * h;
  cache.setActiveLevels({far});
  unchanged();
  std::vector<FieldSample> again;
  cache.sampleBatch(stroke, again);
  for (std::size_t i = 0; i < stroke.size(); ++i) CHECK(again[i].value == field->sample(stroke[i]).value);
  CHECK(cache.stats().voxelsFilled == filled);
  // The new level's band is filled on demand and accurate.
  const Vec3 onFar = onSurface + far * normal;
  const FieldSample s = cache.sample(onFar);
  CHECK(cache.stats().voxelsFilled > filled);
  CHECK(std::abs(s.value - field->sample(onFar).value) <= cache.toleranceVoxels() * h);
  // Far from the new level (8 voxels inside, elsewhere on the sphere, in no resident leaf): exact.
  const Vec3 elsewhereOnSurface = test::surfacePoint(*field, 300);
  const Vec3 between = elsewhereOnSurface - 8.0 * h * field->sample(elsewhereOnSurface).gradient.normalized();
  for (const CachedLeaf& leaf : cache.residentLeaves(false)) REQUIRE(!test::leafHoldsCornerOf(cache, leaf, between));
  const std::uint64_t fallbacks = cache.stats().exactFallbacks;
  CHECK(cache.sample(between).value == field->sample(between).value);
  CHECK(cache.stats().exactFallbacks == fallbacks + 1);

  // No level: nothing new is cached.
  cache.setActiveLevels({});
  CHECK(cache.activeLevels().empty());
  const Vec3 elsewhere = test::surfacePoint(*field, 500);
  for (const CachedLeaf& leaf : cache.residentLeaves(false)) REQUIRE(!test::leafHoldsCornerOf(cache, leaf, elsewhere));
  const std::size_t resident = cache.stats().leavesResident;
  CHECK(cache.sample(elsewhere).value == field->sample(elsewhere).value);
  CHECK(cache.stats().leavesResident == resident);
}

TEST_CASE("fillBands fills whole leaves of the band, and stops when asked to", "[cache][fill]") {
  const auto field = test::loadTestField("torus.obj");
  FieldCache whole(*field, test::optionsAcross(*field, 64));
  const double h = whole.voxelSize();
  // The leaves resident after each wave, as the interrupter is asked.
  struct WaveRecorder : Interrupter {
    const FieldCache* cache = nullptr;
    std::vector<std::size_t> resident;
    bool wasInterrupted(int percent) override {
      CHECK(percent == -1);  // the band's size is not known ahead
      resident.push_back(cache->stats().leavesResident);
      return false;
    }
  } waves;
  waves.cache = &whole;
  const std::vector<std::size_t>& progress = waves.resident;
  // The band is a few waves from the mesh's vertices; 12 waves would be far past it (each
  // wave reaches one leaf further, up to 8 sqrt 3 voxels).
  const std::size_t n = whole.fillBands(field->meshDistance().mesh().vertices, &waves);
  INFO(progress.size() << " waves, " << n << " leaves completed, " << whole.stats().leavesResident << " resident");
  REQUIRE(progress.size() > 1);
  CHECK(progress.size() < 12);  // it stopped by itself: no band leaf left to reach
  CHECK(progress.back() >= n);
  CHECK(std::is_sorted(progress.begin(), progress.end()));
  // n leaves are complete, each within the band test's reach of the level: |f| at its
  // region's centre (its voxel box's centre plus half a voxel) at most (band + sqrt 3) voxels
  // plus the half diagonal 4 sqrt 3. The others hold only corners the complete ones' cells need.
  std::size_t complete = 0;
  double farthest = 0.0;
  for (const CachedLeaf& leaf : whole.residentLeaves(false)) {
    if (leaf.filledVoxels != 512) continue;
    ++complete;
    const Vec3 regionCentre = leaf.voxelCentresWorld.center() + Vec3::Constant(0.5 * h);
    farthest = std::max(farthest, std::abs(field->sample(regionCentre).value) / h);
  }
  INFO("largest |f| at a complete leaf's centre " << farthest << " voxels");
  CHECK(complete == n);
  CHECK(farthest <= whole.bandHalfWidthVoxels() + 5.0 * kSqrt3 + 1e-9);
  CHECK(whole.stats().leavesResident >= n);
  // Every band point is now served without a fill.
  const std::uint64_t filled = whole.stats().voxelsFilled;
  const BandPoints band = sampleBandPoints(*field, 0.0, 3.0 * h, 500, 4);
  std::vector<FieldSample> out;
  whole.sampleBatch(band.pointsWorld, out);
  const FieldCacheStats s = whole.stats();
  CHECK(s.voxelsFilled == filled);
  CHECK(s.misses == 0);
  CHECK(s.exactFallbacks == 0);
  CHECK(s.hits + s.featureFallbacks == band.pointsWorld.size());

  // Stopped after the first wave, and after the third: InterruptedError, the leaves of the
  // waves done kept.
  FieldCache cancelled(*field, test::optionsAcross(*field, 64));
  test::StopAfterSteps once(1);
  CHECK_THROWS_AS(cancelled.fillBands(field->meshDistance().mesh().vertices, &once), InterruptedError);
  CHECK(cancelled.stats().leavesResident == progress[0]);
  CHECK(cancelled.stats().leavesResident < whole.stats().leavesResident);
  FieldCache three(*field, test::optionsAcross(*field, 64));
  test::StopAfterSteps thrice(3);
  CHECK_THROWS_AS(three.fillBands(field->meshDistance().mesh().vertices, &thrice), InterruptedError);
  CHECK(three.stats().leavesResident == progress[2]);
  // Seeds outside every band fill nothing.
  FieldCache none(*field, test::optionsAcross(*field, 64));
  CHECK(none.fillBands({field->bounds().center() + Vec3(0.0, 0.0, 5.0)}) == 0);
  CHECK(none.stats().voxelsFilled == 0);
}

TEST_CASE("bad cache options and levels are rejected with a message", "[cache][fill]") {
  const auto field = test::loadTestField("sphere.obj");
  const auto bad = [&](auto set, const std::string& message) {
    FieldCacheOptions o;
    set(o);
    INFO("expecting: " << message);
    CHECK_THROWS_AS(FieldCache(*field, o), ArgumentError);
    CHECK_THROWS_WITH(FieldCache(*field, o), Catch::Contains(message));
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  bad([&](FieldCacheOptions& o) { o.voxelSize = nan; }, "voxel size must be finite");
  bad([&](FieldCacheOptions& o) { o.voxelSize = inf; }, "voxel size must be finite");
  bad([](FieldCacheOptions& o) { o.voxelSize = 1e-9; }, "too small for the proxy");  // far more than 2^20 voxels across
  bad([](FieldCacheOptions& o) { o.bandHalfWidthVoxels = 0.0; }, "band half-width");
  bad([](FieldCacheOptions& o) { o.bandHalfWidthVoxels = -2.0; }, "band half-width");
  bad([&](FieldCacheOptions& o) { o.bandHalfWidthVoxels = inf; }, "band half-width");
  bad([](FieldCacheOptions& o) { o.toleranceVoxels = 0.0; }, "tolerance");
  bad([&](FieldCacheOptions& o) { o.toleranceVoxels = nan; }, "tolerance");
  bad([](FieldCacheOptions& o) { o.memoryCapBytes = 0; }, "memory cap");
  bad([](FieldCacheOptions& o) { o.memoryCapBytes = 1000; }, "memory cap");
  bad([](FieldCacheOptions& o) { o.minGridSculptRadiusVoxels = -1.0; }, "grid sculpt radius");
  bad([&](FieldCacheOptions& o) { o.minGridSculptRadiusVoxels = nan; }, "grid sculpt radius");

  FieldCache cache(*field);
  CHECK(cache.voxelSize() == Approx(field->meshDistance().bounds().diagonal() / 256.0));
  CHECK(cache.options().voxelSize == cache.voxelSize());
  CHECK(cache.toleranceVoxels() == 0.05);
  CHECK(cache.bandHalfWidthVoxels() == 3.0);
  CHECK_THROWS_AS(cache.setActiveLevels({0.0, nan}), ArgumentError);
  CHECK_THROWS_WITH(cache.setActiveLevels({inf}), Catch::Contains("finite"));
  CHECK(cache.activeLevels() == std::vector<double>{0.0});
}

TEST_CASE("after any change of levels a cache answers as a fresh one made with the new levels", "[cache][fill]") {
  // Painting adds a level per stroke; the cache keeps the band decisions that still hold
  // (most added levels lie between levels in use). The reference is a fresh cache that never
  // saw the old levels, sampled on the same points, bit for bit.
  const auto field = test::loadTestField("torus.obj");
  const FieldCacheOptions options = test::optionsAcross(*field, 96);
  FieldCache cache(*field, options);
  const double h = cache.voxelSize();
  std::vector<Vec3> points;
  for (const double offset : {-5.0, -3.0, 0.0, 2.0, 4.0, 7.0, 12.0, 20.0, 25.0, 40.0}) {
    const BandPoints band = sampleBandPoints(*field, offset * h, 2.0 * h, 150, 5 + int(offset));
    points.insert(points.end(), band.pointsWorld.begin(), band.pointsWorld.end());
  }
  const auto check = [&](const std::vector<double>& levels, const char* what) {
    cache.setActiveLevels(levels);
    FieldCache fresh(*field, options);
    fresh.setActiveLevels(levels);
    std::vector<FieldSample> got, expected;
    cache.sampleBatch(points, got);
    fresh.sampleBatch(points, expected);
    std::size_t fromGrid = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      INFO(what << ", point " << i);
      REQUIRE(got[i].value == expected[i].value);
      REQUIRE(got[i].gradient == expected[i].gradient);
      if (expected[i].value != field->sample(points[i]).value) ++fromGrid;
    }
    INFO(what);
    CHECK(fromGrid > 100);
    CHECK(cache.activeLevels() == fresh.activeLevels());
  };
  check({0.0, 6.0 * h}, "two levels");
  check({0.0, 3.0 * h, 6.0 * h}, "a level between two (no decision changes)");
  check({0.0, 3.0 * h, 4.5 * h, 6.0 * h}, "another between");
  check({0.0, 3.0 * h, 4.5 * h, 6.0 * h, 25.0 * h}, "a level beyond every band (outside decisions dropped)");
  check({-5.0 * h, 0.0, 3.0 * h, 4.5 * h, 6.0 * h, 25.0 * h}, "a level below every band");
  check({0.0, 6.0 * h, 25.0 * h}, "levels removed (every decision dropped)");
  check({0.0, 6.0 * h, 12.0 * h, 25.0 * h}, "a level in the gap between bands");
  check({0.0, 40.0 * h}, "two levels far apart");
  check({0.0, 20.0 * h, 40.0 * h}, "a level in a gap wider than a leaf's test span");
  check({40.0 * h}, "one far level alone");
}
