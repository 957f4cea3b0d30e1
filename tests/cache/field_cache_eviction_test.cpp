// Eviction under a small memory cap: least recently used leaves go first, and answers stay
// those of an uncapped cache (a refilled voxel holds the same integers).

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "cache/band_points.h"
#include "cache_fixtures.h"

using namespace overcoat;

namespace {

// What one leaf costs against the cap: measured on a cache holding some.
std::size_t bytesPerLeaf(const ProxyField& field, const FieldCacheOptions& options) {
  FieldCache probe(field, options);
  probe.sample(test::surfacePoint(field, 0));
  const FieldCacheStats s = probe.stats();
  REQUIRE(s.leavesResident > 0);
  REQUIRE(s.leafBytes % s.leavesResident == 0);
  return s.leafBytes / s.leavesResident;
}

// The same options with a cap no test reaches (1 GiB): the reference cache.
FieldCacheOptions uncapped(FieldCacheOptions options) {
  options.memoryCapBytes = std::size_t(1) << 30;
  return options;
}

// The centre of the cell whose lower corner is voxel (ix, iy, iz).
Vec3 cellCentre(const FieldCache& cache, int ix, int iy, int iz) {
  return cache.voxelOriginWorld() + cache.voxelSize() * Vec3(ix + 0.5, iy + 0.5, iz + 0.5);
}

// 100 points on the unit sphere around c, below z = 0.7 (away from the hot points at the
// top), on a Fibonacci spiral: each about 0.3 (more than a leaf) from the ones before it.
std::vector<Vec3> coldStream(const Vec3& c) {
  std::vector<Vec3> out;
  for (int n = 0; out.size() < 100; ++n) {
    const double z = 0.7 - 1.6 * (n + 0.5) / 100.0, r = std::sqrt(1.0 - z * z), a = 2.39996322972865332 * n;
    out.push_back(c + Vec3(r * std::cos(a), r * std::sin(a), z));
  }
  return out;
}

// The centre of a cell near pWorld whose eight corners lie in one leaf (no corner index on a
// leaf's last voxel layer): at most a voxel and a half away.
Vec3 cellInsideALeaf(const FieldCache& cache, const Vec3& pWorld) {
  const Vec3 u = (pWorld - cache.voxelOriginWorld()) / cache.voxelSize();
  int i[3];
  for (int k = 0; k < 3; ++k) {
    i[k] = int(std::floor(u[k]));
    if ((i[k] & 7) == 7) --i[k];
  }
  return cellCentre(cache, i[0], i[1], i[2]);
}

// Samples `hot`; returns how many voxels that filled.
std::uint64_t sampleCounting(const FieldCache& cache, const Vec3& hot) {
  const std::uint64_t before = cache.stats().voxelsFilled;
  cache.sample(hot);
  return cache.stats().voxelsFilled - before;
}

}  // namespace

TEST_CASE("a cache under a small memory cap evicts leaves and still answers as an uncapped one", "[cache][eviction]") {
  const auto field = test::loadTestField("torus.obj");
  FieldCacheOptions small = test::optionsAcross(*field, 128);
  const std::size_t leafBytes = bytesPerLeaf(*field, small);
  CHECK(leafBytes > 512 * 16);  // the voxel samples at least
  small.memoryCapBytes = 40 * leafBytes;
  FieldCache capped(*field, small);
  FieldCache reference(*field, uncapped(small));
  const double h = capped.voxelSize();

  // Points all around the torus, in batches and one by one, twice over.
  const BandPoints band = sampleBandPoints(*field, 0.0, 3.0 * h, 1500, 31);
  std::vector<FieldSample> expected;
  reference.sampleBatch(band.pointsWorld, expected);
  std::size_t maxResident = 0;
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t begin = 0; begin < band.pointsWorld.size(); begin += 100) {
      const std::vector<Vec3> chunk(band.pointsWorld.begin() + begin,
                                    band.pointsWorld.begin() + std::min(begin + 100, band.pointsWorld.size()));
      std::vector<FieldSample> got;
      capped.sampleBatch(chunk, got);
      for (std::size_t i = 0; i < chunk.size(); ++i) {
        INFO("point " << begin + i << ": exact " << field->sample(chunk[i]).value);
        REQUIRE(got[i].value == expected[begin + i].value);
        REQUIRE(got[i].gradient == expected[begin + i].gradient);
      }
      maxResident = std::max<std::size_t>(maxResident, capped.stats().leavesResident);
    }
    for (std::size_t i = 0; i < band.pointsWorld.size(); i += 7) {
      const FieldSample got = capped.sample(band.pointsWorld[i]);
      REQUIRE(got.value == expected[i].value);
      REQUIRE(got.gradient == expected[i].gradient);
      maxResident = std::max<std::size_t>(maxResident, capped.stats().leavesResident);
    }
  }
  const FieldCacheStats s = capped.stats(), r = reference.stats();
  INFO("capped: " << s.leavesAllocated << " leaves allocated, " << s.leavesEvicted << " evicted, at most "
                  << maxResident << " resident; uncapped: " << r.leavesResident << " leaves");
  CHECK(r.leavesEvicted == 0);
  CHECK(r.leavesResident > 200);
  CHECK(s.leavesEvicted > 0);
  CHECK(s.leavesAllocated == s.leavesEvicted + s.leavesResident);
  CHECK(s.voxelsFilled > r.voxelsFilled);  // refills after eviction
  // Never more than the cap: a leaf over it evicts down to 7/8 of it at once.
  CHECK(maxResident <= 40);
  CHECK(s.leafBytes <= small.memoryCapBytes);
  CHECK(s.leafBytes == s.leavesResident * leafBytes);
}

TEST_CASE("eviction drops the least recently used leaves first", "[cache][eviction]") {
  const auto field = test::loadTestField("sphere.obj");
  FieldCacheOptions o = test::optionsAcross(*field, 128);
  o.memoryCapBytes = 24 * bytesPerLeaf(*field, o);
  FieldCache cache(*field, o);
  const double h = cache.voxelSize();
  const Vec3 c = field->bounds().center();
  // A hot point used between every fill, and a stream of cold points (each new one some
  // leaves away from the ones before).
  // Every cell inside one leaf: each query needs one leaf.
  const Vec3 hot = cellInsideALeaf(cache, c + Vec3(0.0, 0.0, 1.0));
  cache.sample(hot);
  REQUIRE(cache.isCached(hot));
  std::vector<Vec3> cold = coldStream(c);
  for (Vec3& p : cold) p = cellInsideALeaf(cache, p);
  std::uint64_t hotRefills = 0;
  for (const Vec3& p : cold) {
    cache.sample(p);
    hotRefills += sampleCounting(cache, hot);
  }
  CHECK(hotRefills == 0);
  const FieldCacheStats s = cache.stats();
  CHECK(s.leavesEvicted > 50);
  CHECK(s.leavesResident <= 24);
  // The hot point never lost its voxels, the latest cold points are still there, the first
  // ones are gone.
  CHECK(cache.isCached(hot));
  CHECK(cache.isCached(cold.back()));
  CHECK(cache.isCached(cold[cold.size() - 2]));
  for (int i = 0; i < 10; ++i) CHECK(!cache.isCached(cold[i]));
  CHECK(std::abs(cache.sample(hot).value - field->sample(hot).value) <= cache.toleranceVoxels() * h);
}

// The LRU stamp is set on a query's lower-corner leaf only: the other leaves of a hot cell
// age and are evicted (then refilled) although every query reads them.
TEST_CASE("a hot cell spanning several leaves keeps all of them", "[cache][eviction]") {
  const auto field = test::loadTestField("sphere.obj");
  FieldCacheOptions o = test::optionsAcross(*field, 128);
  o.memoryCapBytes = 24 * bytesPerLeaf(*field, o);
  FieldCache cache(*field, o);
  const Vec3 c = field->bounds().center();
  // The top of the sphere, moved to a cell whose corners lie in four leaves (its lower corner
  // on the last voxel layer of a leaf along x and y).
  const Vec3 top = c + Vec3(0.0, 0.0, 1.0);
  const Vec3 u = (top - cache.voxelOriginWorld()) / cache.voxelSize();
  const int ix = (int(std::floor(u.x())) & ~7) + 7, iy = (int(std::floor(u.y())) & ~7) + 7, iz = int(std::floor(u.z()));
  const Vec3 hot = cellCentre(cache, ix, iy, iz);
  REQUIRE(std::abs(field->sample(hot).value) < 2.0 * cache.voxelSize());
  cache.sample(hot);
  cache.sample(hot);
  REQUIRE(cache.isCached(hot));
  std::uint64_t hotRefills = 0;
  for (const Vec3& p : coldStream(c)) {
    cache.sample(p);
    hotRefills += sampleCounting(cache, hot);
  }
  CHECK(cache.stats().leavesEvicted > 50);
  CHECK(hotRefills == 0);
  CHECK(cache.isCached(hot));
}

TEST_CASE("a cache capped at one leaf answers cells whose corners span leaves from the grid", "[cache][eviction]") {
  // Each leaf such a cell allocates evicts the one before it: the lookup can only finish
  // with eviction held off until its corners are read. The answers stay the uncapped ones.
  const auto field = test::loadTestField("torus.obj");
  FieldCacheOptions tiny = test::optionsAcross(*field, 128);
  tiny.memoryCapBytes = bytesPerLeaf(*field, tiny);
  FieldCache capped(*field, tiny);
  FieldCache reference(*field, uncapped(tiny));
  const double h = capped.voxelSize();

  const BandPoints band = sampleBandPoints(*field, 0.0, 1.0 * h, 600, 17);
  std::size_t spanning = 0, fromGrid = 0;
  for (const Vec3& p : band.pointsWorld) {
    const Vec3 u = (p - capped.voxelOriginWorld()) / h;
    bool onLeafFace = false;
    for (int k = 0; k < 3; ++k) onLeafFace = onLeafFace || (int(std::floor(u[k])) & 7) == 7;
    if (!onLeafFace) continue;
    ++spanning;
    const FieldSample expected = reference.sample(p), got = capped.sample(p);
    INFO("point " << p.transpose() << ": exact " << field->sample(p).value);
    REQUIRE(got.value == expected.value);
    REQUIRE(got.gradient == expected.gradient);
    if (expected.value != field->sample(p).value) ++fromGrid;
  }
  const FieldCacheStats s = capped.stats();
  INFO(spanning << " cells span leaves, " << fromGrid << " answered from the grid; capped: "
                << s.leavesAllocated << " allocated, " << s.leavesEvicted << " evicted");
  CHECK(spanning > 100);
  CHECK(fromGrid > spanning / 2);
  CHECK(s.leavesEvicted > 0);
  CHECK(s.leavesResident == 1);
  CHECK(s.exactFallbacks == reference.stats().exactFallbacks);
}
