// The background fill (FieldCache::startPrefill): it fills the bands ahead of need, follows
// level changes and sculpts made under a pause, and never changes an answer. The reference
// is always a cache without it, sampled on the same points, bit for bit.

#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <chrono>
#include <memory>
#include <thread>

#include "cache/band_points.h"
#include "cache_fixtures.h"

using namespace overcoat;

namespace {

#ifdef OVERCOAT_TSAN_BUILD
// TBB's uninstrumented workers reuse stack memory TSan cannot follow: one thread for it, and
// a coarser grid, since the instrumented fills run some 20x slower.
constexpr double kAcross = 48;
std::unique_ptr<tbb::global_control> serialTbbUnderTsan() {
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, 1);
}
#else
constexpr double kAcross = 96;
std::unique_ptr<tbb::global_control> serialTbbUnderTsan() { return nullptr; }
#endif

// Waits until the background fill has nothing left to visit (at most two minutes).
void waitForPrefill(const FieldCache& cache) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (cache.stats().prefillRunning && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  REQUIRE(!cache.stats().prefillRunning);
}

void requireSameAnswers(const FieldCache& cache, const FieldCache& reference, const std::vector<Vec3>& points) {
  std::vector<FieldSample> got, expected;
  cache.sampleBatch(points, got);
  reference.sampleBatch(points, expected);
  for (std::size_t i = 0; i < points.size(); ++i) {
    INFO("point " << i);
    REQUIRE(got[i].value == expected[i].value);
    REQUIRE(got[i].gradient == expected[i].gradient);
  }
}

SculptStroke bump(const ProxyField& field, std::size_t triangle, double radius, double height) {
  const Vec3 p = test::surfacePoint(field, triangle);
  const Vec3 n = field.sample(p).gradient.normalized();
  const Vec3 side = n.unitOrthogonal();
  return SculptStroke{{p - 0.5 * radius * side, p + 0.5 * radius * side}, radius, height};
}

}  // namespace

#ifndef OVERCOAT_TSAN_BUILD  // the worker's threading is the same in the two tests below
TEST_CASE("the background fill fills the band ahead of need without changing an answer", "[cache][prefill]") {
  const auto field = test::loadTestField("torus.obj");
  const FieldCacheOptions options = test::optionsAcross(*field, 96);
  FieldCache cache(*field, options);
  cache.setActiveLevels({0.0, 4.0 * cache.voxelSize()});
  cache.startPrefill();
  cache.startPrefill();  // a second call does nothing
  waitForPrefill(cache);
  const FieldCacheStats filled = cache.stats();
  INFO(filled.prefillLeaves << " leaves in " << filled.prefillSeconds << " s, " << filled.leavesResident << " resident");
  CHECK(filled.prefillLeaves > 100);
  CHECK(filled.leavesResident >= filled.prefillLeaves);
  CHECK(filled.voxelsFilled >= 512 * filled.prefillLeaves);

  // The painting's queries then find their voxels filled: on both levels' bands, all but a
  // few at the flood's edge (corners in leaves beyond the band).
  const double h = cache.voxelSize();
  const BandPoints zero = sampleBandPoints(*field, 0.0, 2.0 * h, 1500, 3);
  const BandPoints four = sampleBandPoints(*field, 4.0 * h, 2.0 * h, 1500, 4);
  std::vector<Vec3> points = zero.pointsWorld;
  points.insert(points.end(), four.pointsWorld.begin(), four.pointsWorld.end());
  FieldCache reference(*field, options);
  reference.setActiveLevels({0.0, 4.0 * h});
  requireSameAnswers(cache, reference, points);
  const FieldCacheStats after = cache.stats();
  CHECK(after.misses <= points.size() / 100);
  CHECK(after.hits >= points.size() * 9 / 10);
  CHECK(reference.stats().misses > points.size() / 10);  // without it, those queries fill
}

TEST_CASE("the background fill follows new levels", "[cache][prefill]") {
  const auto field = test::loadTestField("sphere.obj");
  const FieldCacheOptions options = test::optionsAcross(*field, 96);
  FieldCache cache(*field, options);
  const double h = cache.voxelSize();
  cache.startPrefill();
  waitForPrefill(cache);
  const std::uint64_t atZero = cache.stats().prefillLeaves;
  CHECK(atZero > 50);
  // A level 20 voxels out: a band of its own, disjoint from the first.
  cache.setActiveLevels({0.0, 20.0 * h});
  waitForPrefill(cache);
  CHECK(cache.stats().prefillLeaves > atZero + 50);
  const BandPoints far = sampleBandPoints(*field, 20.0 * h, 2.0 * h, 1000, 9);
  FieldCache reference(*field, options);
  reference.setActiveLevels({0.0, 20.0 * h});
  const std::uint64_t missesBefore = cache.stats().misses;
  requireSameAnswers(cache, reference, far.pointsWorld);
  CHECK(cache.stats().misses - missesBefore <= far.pointsWorld.size() / 100);
}

#endif

TEST_CASE("sculpts made under a pause while the background fill runs are in every answer", "[cache][prefill]") {
  const auto limit = serialTbbUnderTsan();
  const auto field = test::loadTestField("torus.obj");
  const FieldCacheOptions options = test::optionsAcross(*field, kAcross);
  FieldCache cache(*field, options);
  const double h = cache.voxelSize();
  cache.startPrefill();
  const BandPoints band = sampleBandPoints(*field, 0.0, 3.0 * h, 2000, 12);
  // Sculpt, sample and undo while the fill runs: the field changes only under a pause.
  for (std::size_t k = 0; k < 12; ++k) {
    {
      FieldCache::PrefillPause pause(cache);
      if (k % 4 == 3) field->removeLastSculpt();
      else field->addSculpt(bump(*field, 37 * k + 5, 6.0 * h, (k % 2 ? 1.5 : -1.5) * h));
    }
    std::vector<FieldSample> ignored;
    cache.sampleBatch(std::vector<Vec3>(band.pointsWorld.begin() + 100 * k, band.pointsWorld.begin() + 100 * k + 100),
                      ignored);
  }
  waitForPrefill(cache);
  CHECK(cache.stats().prefillLeaves > 20);
  CHECK(cache.stats().gridSculpts > 0);
  // The reference sees the final field only.
  FieldCache reference(*field, options);
  requireSameAnswers(cache, reference, band.pointsWorld);
}

TEST_CASE("a cache whose background fill is running can be destroyed at once", "[cache][prefill]") {
  const auto limit = serialTbbUnderTsan();
  const auto field = test::loadTestField("torus.obj");
  for (int k = 0; k < 3; ++k) {
    FieldCache cache(*field, test::optionsAcross(*field, 2 * kAcross));
    cache.startPrefill();
    std::this_thread::sleep_for(std::chrono::milliseconds(20 * k));
    if (k == 2) {
      FieldCache::PrefillPause pause(cache);  // paused, too
    }
  }
  SUCCEED("destroyed while filling");
}
