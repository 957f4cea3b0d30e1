// Parallel sampling from many threads gives the same answers as serial sampling. This
// file is also built with every source it runs under ThreadSanitizer (cache_tsan_test):
// there TBB's own pool is limited to the calling thread, since libtbb is not instrumented
// and TSan cannot see its hand-offs; the concurrency under test is the cache's own, from
// std::threads sharing one cache.

#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <catch2/catch.hpp>
#include <cstring>
#include <map>
#include <thread>

#include "cache/band_points.h"
#include "cache_fixtures.h"

using namespace overcoat;

namespace {

#ifdef OVERCOAT_TSAN_BUILD
constexpr int kThreads = 4;
constexpr std::size_t kPoints = 600;
#else
constexpr int kThreads = 8;
constexpr std::size_t kPoints = 4000;
#endif

std::unique_ptr<tbb::global_control> tbbLimitForTsan() {
#ifdef OVERCOAT_TSAN_BUILD
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, 1);
#else
  return nullptr;
#endif
}

// Points in the band and far from it, so that threads fill, hit, and fall back at once.
std::vector<Vec3> mixedPoints(const ProxyField& field, double h, std::uint64_t seed) {
  std::vector<Vec3> points = sampleBandPoints(field, 0.0, 3.0 * h, kPoints, seed).pointsWorld;
  const Aabb box = field.bounds().scaled(3.0);
  std::mt19937_64 rng(seed + 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < kPoints / 8; ++i)
    points.push_back(box.lo + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(box.extent()));
  std::shuffle(points.begin(), points.end(), rng);
  return points;
}

}  // namespace

TEST_CASE("sample() from many threads at once equals serial sampling", "[cache][concurrency]") {
  const auto limit = tbbLimitForTsan();
  const auto field = test::loadTestField("torus.obj");
  const FieldCacheOptions options = test::optionsAcross(*field, 96);
  FieldCache serialCache(*field, options);
  const std::vector<Vec3> points = mixedPoints(*field, serialCache.voxelSize(), 41);
  std::vector<FieldSample> serial(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) serial[i] = serialCache.sample(points[i]);

  FieldCache shared(*field, options);
  std::vector<std::vector<FieldSample>> parallel(kThreads, std::vector<FieldSample>(points.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      // Every thread walks all points from its own starting place: the same leaves are
      // wanted by several threads at once.
      for (std::size_t n = 0; n < points.size(); ++n) {
        const std::size_t i = (n + t * points.size() / kThreads) % points.size();
        parallel[t][i] = shared.sample(points[i]);
      }
    });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t)
    for (std::size_t i = 0; i < points.size(); ++i) {
      REQUIRE(parallel[t][i].value == serial[i].value);
      REQUIRE(parallel[t][i].gradient == serial[i].gradient);
    }
  // Every voxel holds the same integers whoever filled it: the voxels both caches filled agree
  // bit for bit.
  std::map<std::array<int, 3>, CachedLeaf> serialLeaves;
  for (const CachedLeaf& leaf : serialCache.residentLeaves(true)) serialLeaves.emplace(leaf.originIndex, leaf);
  std::size_t compared = 0;
  for (const CachedLeaf& leaf : shared.residentLeaves(true)) {
    const auto it = serialLeaves.find(leaf.originIndex);
    if (it == serialLeaves.end()) continue;
    for (int o = 0; o < 512; ++o)
      if (!std::isnan(leaf.values[o]) && !std::isnan(it->second.values[o])) {
        ++compared;
        REQUIRE(std::memcmp(&leaf.values[o], &it->second.values[o], sizeof(float)) == 0);
      }
  }
  CHECK(compared > 1000);
  const FieldCacheStats s = shared.stats();
  CHECK(s.hits > 0);
  CHECK(s.exactFallbacks > 0);
  CHECK(s.hits + s.misses + s.exactFallbacks + s.featureFallbacks == kThreads * points.size());
}

TEST_CASE("sampleBatch and level changes from many threads give the serial answers", "[cache][concurrency]") {
  const auto limit = tbbLimitForTsan();
  const auto field = test::loadTestField("sphere.obj");
  const FieldCacheOptions options = test::optionsAcross(*field, 96);
  FieldCache reference(*field, options);
  const std::vector<Vec3> points = mixedPoints(*field, reference.voxelSize(), 42);
  std::vector<FieldSample> expected(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) expected[i] = reference.sample(points[i]);

  FieldCache shared(*field, options);
  std::atomic<std::size_t> mismatches{0};
  std::atomic<int> levelChanges{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      int batch = 0;
      for (int round = 0; round < 2; ++round) {
        // Batches of different sizes and offsets per thread.
        const std::size_t size = 50 + 37 * t;
        for (std::size_t begin = (t * 101) % points.size(); begin < points.size(); begin += size, ++batch) {
          const std::vector<Vec3> chunk(points.begin() + begin, points.begin() + std::min(begin + size, points.size()));
          std::vector<FieldSample> got;
          shared.sampleBatch(chunk, got);
          for (std::size_t i = 0; i < chunk.size(); ++i)
            if (!(got[i].value == expected[begin + i].value && got[i].gradient == expected[begin + i].gradient))
              ++mismatches;
          // Re-setting the levels drops every band decision while others sample; the field
          // does not change, so no answer may change.
          if (t == 1 && batch % 2 == 0) {
            shared.setActiveLevels({0.0});
            ++levelChanges;
          }
          if (t == 2) (void)shared.stats();
          if (t == 3) (void)shared.residentLeaves(batch % 2 == 0);
        }
      }
    });
  for (std::thread& th : threads) th.join();
  CHECK(mismatches == 0);
  CHECK(levelChanges >= 4);
  const FieldCacheStats s = shared.stats();
  CHECK(s.hits > 0);
  CHECK(s.exactFallbacks > 0);
  CHECK(s.leavesEvicted == 0);
}

TEST_CASE("sampling from many threads under a small memory cap gives the serial answers", "[cache][concurrency]") {
  const auto limit = tbbLimitForTsan();
  const auto field = test::loadTestField("sphere.obj");
  FieldCacheOptions options = test::optionsAcross(*field, 96);
  FieldCache reference(*field, options);
  const std::vector<Vec3> points = mixedPoints(*field, reference.voxelSize(), 44);
  std::vector<FieldSample> expected(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) expected[i] = reference.sample(points[i]);
  const std::size_t leafBytes = reference.stats().leafBytes / reference.stats().leavesResident;
  // A quarter of what the points need, and a single leaf: there every cell whose corners
  // span leaves is looked up with eviction held off (the exclusive round).
  const std::size_t quarter = std::max<std::size_t>(reference.stats().leafBytes / 4, 64 * leafBytes);
  const std::size_t cap = GENERATE_COPY(quarter, leafBytes);
  options.memoryCapBytes = cap;
  FieldCache capped(*field, options);
  std::atomic<std::size_t> mismatches{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t n = 0; n < points.size(); ++n) {
        const std::size_t i = (n * 7 + t * points.size() / kThreads) % points.size();
        const FieldSample got = capped.sample(points[i]);
        if (got.value != expected[i].value || got.gradient != expected[i].gradient) ++mismatches;
      }
    });
  for (std::thread& th : threads) th.join();
  INFO("cap " << cap / leafBytes << " leaves");
  CHECK(mismatches == 0);
  const FieldCacheStats s = capped.stats();
  CHECK(s.leavesEvicted > 0);
  CHECK(s.exactFallbacks == kThreads * reference.stats().exactFallbacks);  // each thread asks every point
  CHECK(s.leafBytes <= options.memoryCapBytes + 8 * kThreads * leafBytes);
}

TEST_CASE("crossCheck and levelDistanceBound are safe to call from many threads", "[cache][concurrency]") {
  const auto limit = tbbLimitForTsan();
  const auto field = test::loadTestField("star.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 96));
  const std::vector<Vec3> points = mixedPoints(*field, cache.voxelSize(), 43);
  std::vector<std::thread> threads;
  std::atomic<bool> bad{false};
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      if (t % 2 == 0) {
        const std::vector<double> e = cache.crossCheck(points);
        for (const double v : e)
          if (!(v >= 0.0) || v > 0.87) bad = true;
      } else {
        for (const Vec3& p : points)
          if (!(cache.levelDistanceBound(p, 0.0, cache.sample(p)) >= 0.0)) bad = true;
      }
    });
  for (std::thread& th : threads) th.join();
  CHECK(!bad);
  CHECK(cache.stats().crossChecked == points.size() * ((kThreads + 1) / 2));
  CHECK(cache.stats().maxErrorVoxels <= 0.87);
}
