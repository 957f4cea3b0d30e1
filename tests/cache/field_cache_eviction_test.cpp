// Eviction under a small memory cap keeps answers correct.

#include <catch2/catch.hpp>
#include <cmath>

#include "cache/band_points.h"
#include "cache_fixtures.h"

using namespace overcoat;

TEST_CASE("a cache under a small memory cap evicts leaves and still answers correctly", "[cache][eviction]") {
  const auto field = test::loadTestField("torus.obj");
  FieldCacheOptions small = test::optionsAcross(*field, 128);
  small.memoryCapBytes = 40 * 2200;  // about 40 leaves
  FieldCache capped(*field, small);
  FieldCacheOptions roomy = small;
  roomy.memoryCapBytes = std::size_t(1) << 30;
  FieldCache reference(*field, roomy);
  const double h = capped.voxelSize();

  // Points all around the torus, in batches and one by one, twice over.
  const BandPoints band = sampleBandPoints(*field, 0.0, 3.0 * h, 1500, 31);
  std::vector<FieldSample> expected;
  reference.sampleBatch(band.pointsWorld, expected);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t begin = 0; begin < band.pointsWorld.size(); begin += 100) {
      const std::vector<Vec3> chunk(band.pointsWorld.begin() + begin,
                                    band.pointsWorld.begin() + std::min(begin + 100, band.pointsWorld.size()));
      std::vector<FieldSample> got;
      capped.sampleBatch(chunk, got);
      for (std::size_t i = 0; i < chunk.size(); ++i) {
        // Refilled leaves hold the same exact values: the same answers as an uncapped cache.
        REQUIRE(got[i].value == expected[begin + i].value);
        REQUIRE(got[i].gradient == expected[begin + i].gradient);
      }
    }
    for (std::size_t i = 0; i < band.pointsWorld.size(); i += 7)
      REQUIRE(capped.sample(band.pointsWorld[i]).value == expected[i].value);
  }
  const FieldCacheStats s = capped.stats();
  CHECK(s.leavesEvicted > 0);
  CHECK(s.leavesFilled > reference.stats().leavesFilled);  // refills after eviction
  // Over the cap only by the leaves the last operation needed.
  CHECK(s.leafBytes <= small.memoryCapBytes + 8 * 100 * 2200);
  CHECK(reference.stats().leavesEvicted == 0);
}

TEST_CASE("eviction drops the least recently used leaves first", "[cache][eviction]") {
  const auto field = test::loadTestField("sphere.obj");
  FieldCacheOptions o = test::optionsAcross(*field, 128);
  o.memoryCapBytes = 24 * 2200;
  FieldCache cache(*field, o);
  const double h = cache.voxelSize();
  const Vec3 c = field->bounds().center();
  // A hot point used between every fill, and a stream of cold points around the sphere.
  const Vec3 hot = c + Vec3(0.0, 0.0, 1.0);
  cache.sample(hot);
  REQUIRE(cache.isCached(hot));
  for (int i = 0; i < 200; ++i) {
    const double a = 2.0 * M_PI * i / 200.0;
    const Vec3 cold = c + Vec3(std::cos(a), std::sin(a), 0.0);
    cache.sample(cold);
    cache.sample(hot);
  }
  CHECK(cache.stats().leavesEvicted > 0);
  CHECK(cache.isCached(hot));
  CHECK(std::abs(cache.sample(hot).value - field->sample(hot).value) <= cache.toleranceVoxels() * h);
}
