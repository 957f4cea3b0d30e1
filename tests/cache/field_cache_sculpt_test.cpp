// Sculpt strokes reach the cache by themselves: kernels are added to (and taken back from)
// the filled voxels in fixed point, nothing is refilled, and the result does not depend on
// whether a voxel was filled before or after a stroke.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <map>
#include <random>

#include "cache/band_points.h"
#include "cache_fixtures.h"
#include "field/sculpt_index.h"
#include "field/sculpt_kernel.h"

using namespace overcoat;

namespace {

std::uint32_t bitsOf(float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

bool bitwiseEqual(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

Vec3 voxelCentre(const FieldCache& cache, const CachedLeaf& leaf, int offset) {
  return leaf.voxelCentresWorld.lo + cache.voxelSize() * Vec3(offset >> 6, (offset >> 3) & 7, offset & 7);
}

std::map<std::array<int, 3>, CachedLeaf> byOrigin(const std::vector<CachedLeaf>& leaves) {
  std::map<std::array<int, 3>, CachedLeaf> out;
  for (const CachedLeaf& leaf : leaves) out.emplace(leaf.originIndex, leaf);
  return out;
}

// Random strokes on the unit sphere (centre c) within `spreadRadians` of +z: dabs and short
// polylines, radius in [rMin, rMax] and height in [-hMax, hMax] times the radius (both in
// world units), with the amplitude measured on the field as it is when each is added.
std::vector<SculptStroke> addRandomSculpts(ProxyField& field, const Vec3& c, int count, double rMin, double rMax,
                                           double heightFraction, double spreadRadians, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<SculptStroke> added;
  const auto onSphere = [&](double theta, double phi) -> Vec3 {
    return c + Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  for (int n = 0; n < count; ++n) {
    SculptStroke s;
    s.radius = rMin + (rMax - rMin) * u(rng);
    const double theta = spreadRadians * std::sqrt(u(rng)), phi = 2.0 * M_PI * u(rng);
    const int points = 1 + int(4 * u(rng));
    for (int k = 0; k < points; ++k) s.pointsWorld.push_back(onSphere(theta + 0.3 * s.radius * k, phi + 0.2 * k * s.radius));
    const double height = heightFraction * s.radius * (2.0 * u(rng) - 1.0);
    s.amplitude = field.amplitudeForHeight(s.pointsWorld, height);
    field.addSculpt(s);
    added.push_back(s);
  }
  return added;
}

// Points x with |f(x)| <= halfWidth inside the support of one of the strokes, drawn uniformly
// from the supports' boxes and kept by the exact field.
std::vector<Vec3> bandPointsInSupports(const ProxyField& field, const std::vector<SculptStroke>& strokes,
                                       double halfWidth, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> out;
  for (std::size_t tries = 0; out.size() < count && tries < 2000 * count; ++tries) {
    const SculptStroke& s = strokes[std::size_t(u(rng) * strokes.size()) % strokes.size()];
    const Aabb box = s.supportBounds();
    const Vec3 p = box.lo + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(box.extent());
    if (polylineDistance(p, s) < s.radius && std::abs(field.sample(p).value) <= halfWidth) out.push_back(p);
  }
  return out;
}

struct Errors {
  double p99 = 0.0, max = 0.0;  // voxels
  std::size_t flipsBeyondTolerance = 0;
};

// The cache against ProxyField::sample at the points; checks on a subset that the exact field
// is the proxy distance minus the brute-force sum of every kernel.
Errors compareWithExact(const FieldCache& cache, const ProxyField& field, const std::vector<Vec3>& points) {
  std::vector<FieldSample> cached;
  cache.sampleBatch(points, cached);
  const double h = cache.voxelSize();
  Errors e;
  std::vector<double> err;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const FieldSample exact = field.sample(points[i]);
    if (i % 16 == 0) {
      const double brute = field.sampleProxy(points[i]).value - SculptIndex::evaluateBruteForce(points[i], field.sculpts()).value;
      REQUIRE(std::abs(brute - exact.value) <= 1e-9 * h);
    }
    err.push_back(std::abs(cached[i].value - exact.value) / h);
    if ((cached[i].value < 0.0) != (exact.value < 0.0) && std::abs(exact.value) > cache.toleranceVoxels() * h)
      ++e.flipsBeyondTolerance;
  }
  std::sort(err.begin(), err.end());
  e.p99 = err[err.size() * 99 / 100];
  e.max = err.back();
  return e;
}

}  // namespace

TEST_CASE("a sculpt reaches the cache by itself: kernels added over the filled voxels, none refilled, undo exact",
          "[cache][sculpt]") {
  auto field = test::loadTestField("sphere.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 96));
  const double h = cache.voxelSize();
  test::fillBandsFromVertices(cache);
  const std::vector<CachedLeaf> before = cache.residentLeaves(true);
  REQUIRE(before.size() > 100);

  // An outward bump of 6 voxels on the side facing +x (radius about 7 voxels: on the grid).
  const Vec3 centre = field->bounds().center();
  const Vec3 a = centre + Vec3(1.0, 0.0, 0.0), b = centre + Vec3(0.95, 0.3, 0.0);
  SculptStroke stroke;
  stroke.pointsWorld = {a, b};
  stroke.radius = 0.25;
  REQUIRE(stroke.radius >= cache.options().minGridSculptRadiusVoxels * h);
  stroke.amplitude = field->amplitudeForHeight(stroke.pointsWorld, 6.0 * h);
  REQUIRE(stroke.amplitude > 0.0);  // outward
  const Vec3 probe = centre + (0.5 * (a + b) - centre).normalized();  // on the unsculpted surface, in the support
  const FieldSample unsculpted = cache.sample(probe);
  REQUIRE(cache.isCached(probe));
  const FieldCacheStats s0 = cache.stats();

  field->addSculpt(stroke);  // nothing is called on the cache
  const FieldSample sculpted = cache.sample(probe);
  const FieldCacheStats s1 = cache.stats();
  INFO("probe: unsculpted " << unsculpted.value / h << ", cached " << sculpted.value / h << ", exact "
                            << field->sample(probe).value / h << " voxels");
  CHECK(field->sample(probe).value < unsculpted.value - 3.0 * h);  // the sculpt moved the field there
  CHECK(std::abs(sculpted.value - field->sample(probe).value) <= cache.toleranceVoxels() * h);
  CHECK(s1.voxelsFilled == s0.voxelsFilled);  // updated in place, not refilled
  CHECK(s1.hits == s0.hits + 1);
  CHECK(s1.sculptKernelsApplied == 1);
  CHECK(s1.sculptVoxelsUpdated > 0);
  CHECK(s1.gridSculpts == 1);
  CHECK(s1.exactSculpts == 0);
  CHECK(s1.leavesInvalidated == 0);

  // Every leaf is still resident (same serial); voxels in the support hold the sculpted
  // exact field, the others are bit for bit what they were.
  const auto after = [&] {
    std::map<std::uint64_t, CachedLeaf> m;
    for (const CachedLeaf& leaf : cache.residentLeaves(true)) m.emplace(leaf.serial, leaf);
    return m;
  }();
  std::size_t changed = 0, untouched = 0, updatedCount = 0;
  double worst = 0.0;
  for (const CachedLeaf& leaf : before) {
    const auto it = after.find(leaf.serial);
    REQUIRE(it != after.end());
    for (int o = 0; o < 512; ++o) {
      if (std::isnan(leaf.values[o])) {
        CHECK(std::isnan(it->second.values[o]));  // not filled by the update either
        continue;
      }
      const Vec3 p = voxelCentre(cache, leaf, o);
      const double kernel = stroke.amplitude * sculptKernel(polylineDistance(p, stroke), stroke.radius);
      const float now = it->second.values[o];
      if (polylineDistance(p, stroke) >= stroke.radius) {
        ++untouched;
        CHECK(bitsOf(now) == bitsOf(leaf.values[o]));
      } else {
        ++updatedCount;
        if (std::abs(kernel) > 1e-3 * h) {
          ++changed;
          CHECK(now != leaf.values[o]);
        }
        worst = std::max(worst, std::abs(double(now) - field->sample(p).value) / h);
      }
    }
  }
  INFO("voxels in the support " << updatedCount << " (changed " << changed << "), outside " << untouched
                                << "; largest |stored - exact| in the support " << worst << " voxel");
  CHECK(changed > 100);
  CHECK(untouched > changed);
  CHECK(worst <= 1e-4);
  CHECK(s1.sculptVoxelsUpdated == updatedCount);

  // Undo: again by itself; every voxel is back, bit for bit, and still nothing was refilled.
  field->removeLastSculpt();
  const FieldSample undone = cache.sample(probe);
  CHECK(undone.value == unsculpted.value);
  CHECK(undone.gradient == unsculpted.gradient);
  const FieldCacheStats s2 = cache.stats();
  CHECK(s2.voxelsFilled == s0.voxelsFilled);
  CHECK(s2.sculptKernelsApplied == 2);
  CHECK(s2.sculptVoxelsUpdated == 2 * updatedCount);
  CHECK(s2.gridSculpts == 0);
  std::size_t compared = 0;
  for (const CachedLeaf& leaf : cache.residentLeaves(true))
    for (const CachedLeaf& old : before)
      if (old.serial == leaf.serial) {
        ++compared;
        CHECK(bitwiseEqual(leaf.values, old.values));
      }
  CHECK(compared == before.size());
}

TEST_CASE("a voxel filled after a sculpt holds the same integers as one filled before and updated",
          "[cache][sculpt]") {
  auto fieldA = test::loadTestField("sphere.obj");
  auto fieldB = test::loadTestField("sphere.obj");
  FieldCache early(*fieldA, test::optionsAcross(*fieldA, 96));  // fills, then sculpts
  FieldCache late(*fieldB, test::optionsAcross(*fieldB, 96));   // sculpts, then fills
  const double h = early.voxelSize();
  const Vec3 c = fieldA->bounds().center();
  // Overlapping strokes of both signs, a polyline crossing many leaves among them, all on
  // the grid (radius >= 4 voxels).
  std::vector<SculptStroke> strokes(4);
  strokes[0].pointsWorld = {c + Vec3(0.0, 0.0, 1.0), c + Vec3(0.3, 0.0, 0.95), c + Vec3(0.6, 0.1, 0.8), c + Vec3(0.8, 0.3, 0.5)};
  strokes[0].radius = 6.0 * h;
  strokes[0].amplitude = 2.0 * h;
  strokes[1].pointsWorld = {c + Vec3(0.2, 0.05, 0.98)};
  strokes[1].radius = 12.0 * h;
  strokes[1].amplitude = -3.0 * h;
  strokes[2].pointsWorld = {c + Vec3(0.6, 0.0, 0.8), c + Vec3(0.6, 0.3, 0.75)};
  strokes[2].radius = 4.5 * h;
  strokes[2].amplitude = 2.5 * h;
  strokes[3].pointsWorld = {c + Vec3(0.0, 0.3, 0.95)};  // added and taken back in `early` only
  strokes[3].radius = 9.0 * h;
  strokes[3].amplitude = 4.0 * h;
  const std::vector<Vec3> seeds = fieldA->meshDistance().mesh().vertices;

  // early: part of the band before the strokes (whole leaves and single query cells), the
  // rest after, with an extra stroke added and undone in between.
  test::fillBandsForWaves(early, seeds, 2);
  const BandPoints probes = sampleBandPoints(*fieldA, 0.0, 3.0 * h, 300, 61);
  std::vector<FieldSample> out;
  early.sampleBatch(probes.pointsWorld, out);
  fieldA->addSculpt(strokes[0]);
  early.sample(c + Vec3(0.0, 0.0, 1.0));
  fieldA->addSculpt(strokes[1]);
  fieldA->addSculpt(strokes[3]);
  early.sample(c + Vec3(0.0, 0.0, 1.0));
  fieldA->removeLastSculpt();
  fieldA->addSculpt(strokes[2]);
  test::fillBandsFromVertices(early);
  CHECK(early.stats().sculptKernelsApplied == 5);
  CHECK(early.stats().gridSculpts == 3);

  for (const int k : {0, 1, 2}) fieldB->addSculpt(strokes[k]);
  test::fillBandsFromVertices(late);
  CHECK(late.stats().sculptKernelsApplied == 3);

  const auto a = byOrigin(early.residentLeaves(true)), b = byOrigin(late.residentLeaves(true));
  std::size_t compared = 0, inSupport = 0, differ = 0;
  for (const auto& [origin, leafA] : a) {
    const auto it = b.find(origin);
    if (it == b.end()) continue;
    for (int o = 0; o < 512; ++o) {
      if (std::isnan(leafA.values[o]) || std::isnan(it->second.values[o])) continue;
      ++compared;
      const Vec3 p = voxelCentre(early, leafA, o);
      for (const SculptStroke& s : strokes)
        if (polylineDistance(p, s) < s.radius) {
          ++inSupport;
          break;
        }
      if (bitsOf(leafA.values[o]) != bitsOf(it->second.values[o])) ++differ;
    }
  }
  INFO(compared << " voxels filled in both, " << inSupport << " of them in a support");
  CHECK(differ == 0);
  CHECK(compared > 20000);
  CHECK(inSupport > 1000);
  // And the two answer alike where both have the cells filled.
  const BandPoints band = sampleBandPoints(*fieldA, 0.0, 2.0 * h, 500, 62);
  std::size_t same = 0;
  for (const Vec3& p : band.pointsWorld) {
    if (!early.isCached(p) || !late.isCached(p)) continue;
    ++same;
    const FieldSample x = early.sample(p), y = late.sample(p);
    CHECK(x.value == y.value);
    CHECK(x.gradient == y.gradient);
  }
  CHECK(same > 400);
}

TEST_CASE("the cached sculpted field agrees with the exact one in the band", "[cache][sculpt]") {
  auto field = test::loadTestField("sphere.obj");
  FieldCache before(*field, test::optionsAcross(*field, 128));  // filled before the sculpts
  const double h = before.voxelSize();
  const Vec3 c = field->bounds().center();
  std::vector<FieldSample> out;
  before.sampleBatch(sampleBandPoints(*field, 0.0, 3.0 * h, 3000, 71).pointsWorld, out);
  // 30 strokes of radius 8-16 voxels and height up to 0.3 R, over the upper half.
  const std::vector<SculptStroke> strokes = addRandomSculpts(*field, c, 30, 8.0 * h, 16.0 * h, 0.3, 1.2, 72);
  FieldCache after(*field, test::optionsAcross(*field, 128));  // filled after them

  const std::vector<Vec3> points = bandPointsInSupports(*field, strokes, 3.0 * h, 3000, 73);
  REQUIRE(points.size() == 3000);
  const Errors eb = compareWithExact(before, *field, points), ea = compareWithExact(after, *field, points);
  INFO("filled before: p99 " << eb.p99 << " max " << eb.max << "; filled after: p99 " << ea.p99 << " max " << ea.max
                             << " voxels");
  CHECK(before.stats().gridSculpts == 30);
  CHECK(before.stats().sculptVoxelsUpdated > 0);
  CHECK(eb.p99 <= before.toleranceVoxels());
  CHECK(ea.p99 <= after.toleranceVoxels());
  CHECK(eb.max <= 2.0 * before.toleranceVoxels());
  CHECK(ea.max <= 2.0 * after.toleranceVoxels());
  CHECK(eb.flipsBeyondTolerance == 0);
  CHECK(ea.flipsBeyondTolerance == 0);
}

TEST_CASE("kernels narrower than the grid holds are evaluated exactly", "[cache][sculpt]") {
  auto field = test::loadTestField("sphere.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 128));
  const double h = cache.voxelSize();
  const Vec3 c = field->bounds().center();
  std::vector<FieldSample> out;
  cache.sampleBatch(sampleBandPoints(*field, 0.0, 3.0 * h, 2000, 81).pointsWorld, out);
  // 20 narrow strokes (radius 1.5-3.5 voxels, height up to 0.5 R) and one wide one.
  std::vector<SculptStroke> narrow = addRandomSculpts(*field, c, 20, 1.5 * h, 3.5 * h, 0.5, 0.8, 82);
  SculptStroke wide;
  wide.pointsWorld = {c + Vec3(0.0, 0.0, 1.0)};
  wide.radius = 10.0 * h;
  wide.amplitude = field->amplitudeForHeight(wide.pointsWorld, 2.0 * h);
  field->addSculpt(wide);
  const std::vector<Vec3> points = bandPointsInSupports(*field, narrow, 3.0 * h, 2000, 83);
  REQUIRE(points.size() == 2000);
  const Errors e = compareWithExact(cache, *field, points);
  INFO("near narrow kernels: p99 " << e.p99 << " max " << e.max << " voxels");
  const FieldCacheStats s = cache.stats();
  CHECK(s.exactSculpts == 20);
  CHECK(s.gridSculpts == 1);
  CHECK(s.sculptKernelsApplied == 1);
  CHECK(e.max <= cache.toleranceVoxels());
  CHECK(e.flipsBeyondTolerance == 0);
  // The narrow kernels changed no voxel: without the wide one, the voxels are the proxy's.
  field->removeLastSculpt();
  cache.sample(points[0]);  // catches up
  CHECK(cache.stats().gridSculpts == 0);
  double worst = 0.0;
  for (const CachedLeaf& leaf : cache.residentLeaves(true))
    for (int o = 0; o < 512; ++o)
      if (!std::isnan(leaf.values[o]))
        worst = std::max(worst, std::abs(leaf.values[o] - field->sampleProxy(voxelCentre(cache, leaf, o)).value) / h);
  CHECK(worst <= 1e-4);
  CHECK(cache.stats().exactSculpts == 20);
}

TEST_CASE("many small steep overlapping sculpts stay within twice the tolerance", "[cache][sculpt]") {
  auto field = test::loadTestField("sphere.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 128));
  const double h = cache.voxelSize();
  const Vec3 c = field->bounds().center();
  std::vector<FieldSample> out;
  cache.sampleBatch(sampleBandPoints(*field, 0.0, 3.0 * h, 2000, 91).pointsWorld, out);
  // 100 strokes of radius 4-6 voxels and height up to 0.5 R, crowded in a cap of 0.35 rad
  // (about 13 voxels across per stroke radius): each overlaps many others.
  const std::vector<SculptStroke> strokes = addRandomSculpts(*field, c, 100, 4.0 * h, 6.0 * h, 0.5, 0.35, 92);
  const std::vector<Vec3> points = bandPointsInSupports(*field, strokes, 3.0 * h, 4000, 93);
  REQUIRE(points.size() == 4000);
  const Errors e = compareWithExact(cache, *field, points);
  FieldCache fresh(*field, test::optionsAcross(*field, 128));
  const Errors f = compareWithExact(fresh, *field, points);
  INFO("updated: p99 " << e.p99 << " max " << e.max << "; filled after: p99 " << f.p99 << " max " << f.max << " voxels");
  CHECK(cache.stats().gridSculpts == 100);
  CHECK(e.p99 <= 2.0 * cache.toleranceVoxels());
  CHECK(f.p99 <= 2.0 * fresh.toleranceVoxels());
  CHECK(e.flipsBeyondTolerance == 0);
  CHECK(f.flipsBeyondTolerance == 0);
}

TEST_CASE("the band follows a sculpted surface that moved out of the old band", "[cache][sculpt]") {
  auto field = test::loadTestField("sphere.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 96));
  const double h = cache.voxelSize();
  const Vec3 centre = field->bounds().center(), top = centre + Vec3(0.0, 0.0, 1.0);
  // Query well outside the sphere first: rejected (outside the band), answered exactly. (A
  // leaf is rejected when |f| at its centre, up to 4 sqrt 3 voxels away, exceeds the band
  // plus sqrt 3 plus its half diagonal 4 sqrt 3: about 18.6 voxels for the probe's leaf.)
  const Vec3 probe = top + Vec3(0.0, 0.0, 20.0 * h);
  CHECK(cache.sample(probe).value == field->sample(probe).value);
  CHECK(cache.stats().exactFallbacks == 1);
  CHECK(cache.stats().leavesRejected >= 1);

  // A big outward bump puts the surface at the probe: f(probe) = 20h - K C(20h, R) = 0.
  SculptStroke stroke;
  stroke.pointsWorld = {top};
  stroke.radius = 1.6;
  stroke.amplitude = 20.0 * h / sculptKernel(20.0 * h, stroke.radius);
  field->addSculpt(stroke);
  REQUIRE(std::abs(field->sample(probe).value) < 3.0 * h);
  const FieldSample s = cache.sample(probe);
  CHECK(cache.stats().voxelsFilled > 0);
  CHECK(cache.stats().exactFallbacks == 1);
  CHECK(std::abs(s.value - field->sample(probe).value) <= cache.toleranceVoxels() * h);

  // And the sculpted band, sampled at random, is as accurate as an unsculpted one.
  const BandPoints band = sampleBandPoints(*field, 0.0, 3.0 * h, 1000, 21);
  std::vector<FieldSample> cached;
  cache.sampleBatch(band.pointsWorld, cached);
  std::vector<double> err;
  for (std::size_t i = 0; i < cached.size(); ++i) err.push_back(std::abs(cached[i].value - band.samples[i].value) / h);
  std::sort(err.begin(), err.end());
  INFO("p99 " << err[err.size() * 99 / 100] << " max " << err.back() << " voxels");
  CHECK(err[err.size() * 99 / 100] <= cache.toleranceVoxels());
  CHECK(cache.stats().exactFallbacks == 1);
}

TEST_CASE("levelDistanceBound is a safe step for the cached field, sculpted or not", "[cache][sculpt]") {
  auto field = test::loadTestField("sphere.obj");
  const Vec3 top = field->bounds().center() + Vec3(0.0, 0.0, 1.0);
  SculptStroke stroke;
  stroke.pointsWorld = {top, top + Vec3(0.3, 0.0, -0.05)};
  stroke.radius = 0.3;
  stroke.amplitude = field->amplitudeForHeight(stroke.pointsWorld, 0.1);
  field->addSculpt(stroke);
  FieldCache cache(*field, test::optionsAcross(*field, 128));
  const double h = cache.voxelSize();
  // A narrow stroke too, evaluated exactly at each query.
  SculptStroke narrow;
  narrow.pointsWorld = {top + Vec3(-0.2, 0.0, -0.02)};
  narrow.radius = 2.0 * h;
  narrow.amplitude = field->amplitudeForHeight(narrow.pointsWorld, 0.8 * h);
  field->addSculpt(narrow);
  const BandPoints band = sampleBandPoints(*field, 0.0, 3.0 * h, 400, 22);
  std::mt19937_64 rng(23);
  std::normal_distribution<double> g(0.0, 1.0);
  std::size_t checked = 0;
  for (const Vec3& p : band.pointsWorld) {
    const FieldSample s = cache.sample(p);
    const double bound = cache.levelDistanceBound(p, 0.0, s);
    REQUIRE(bound >= 0.0);
    if (bound < 0.05 * h) continue;
    ++checked;
    // Within the bound, in any direction, the cached field keeps its sign.
    for (int d = 0; d < 4; ++d) {
      const Vec3 dir = Vec3(g(rng), g(rng), g(rng)).normalized();
      for (int k = 1; k <= 8; ++k) {
        const FieldSample q = cache.sample(p + (bound * k / 8.0) * dir);
        CHECK((q.value > 0.0) == (s.value > 0.0));
      }
    }
  }
  CHECK(checked > 200);
  CHECK(cache.stats().exactSculpts == 1);
}

TEST_CASE("traceLevel on a heavily sculpted cache finds the cached field's first crossing", "[cache][sculpt][trace]") {
  auto field = test::loadTestField("sphere.obj");
  const Vec3 c = field->bounds().center();
  const double h = field->meshDistance().bounds().diagonal() / 128.0;
  // 150 strokes of radius 4-16 voxels, raised and dug by up to 0.4 R (K up to the tool's
  // limit), crowded on one cap so that each point lies under many of them.
  const std::vector<SculptStroke> strokes = addRandomSculpts(*field, c, 150, 4.0 * h, 16.0 * h, 0.4, 0.6, 95);
  FieldCache cache(*field, test::optionsAcross(*field, 128));
  const std::vector<double> levels = {0.0, 2.0 * h};
  cache.setActiveLevels(levels);
  std::mt19937_64 rng(96);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0;
  for (int r = 0; r < 60; ++r) {
    // Towards a point of the sculpted cap from outside, obliquely.
    const Vec3 target = strokes[std::size_t(r * 7) % strokes.size()].pointsWorld.front() + 0.05 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 dir = ((target - c).normalized() * -1.0 + 0.6 * Vec3(u(rng), u(rng), u(rng))).normalized();
    const Vec3 origin = target - 1.5 * dir;
    for (const double level : levels) {
      const SphereTraceResult t = cache.traceLevel(origin, dir, level, 0.0, {});
      // The cached field along the ray every 0.1 voxel: its first sign change of F - level.
      const double g0 = cache.sample(origin).value - level;
      double first = -1.0;
      for (double s = 0.1 * h; s < 3.0; s += 0.1 * h)
        if ((cache.sample(origin + s * dir).value - level < 0.0) != (g0 < 0.0)) {
          first = s;
          break;
        }
      INFO("ray " << r << " level " << level / h << " voxels: traced " << (t.hit() ? t.t : -1.0) << ", first crossing "
                  << first);
      REQUIRE(t.hit() == (first >= 0.0));
      if (!t.hit()) continue;
      ++hits;
      CHECK(t.t <= first + 0.01 * h);
      CHECK(t.t >= first - 0.11 * h);
    }
  }
  CHECK(hits > 80);
}

TEST_CASE("traceLevel's answer does not depend on which cells are filled", "[cache][sculpt][trace]") {
  auto field = test::loadTestField("sphere.obj");
  const Vec3 c = field->bounds().center();
  const double h = field->meshDistance().bounds().diagonal() / 128.0;
  const std::vector<SculptStroke> strokes = addRandomSculpts(*field, c, 150, 4.0 * h, 16.0 * h, 0.4, 0.6, 97);
  const std::vector<double> levels = {0.0, 2.0 * h};
  // One cache filled only by the rays themselves, one with whole bands filled first, one with
  // scattered cells filled first by samples near the surface.
  FieldCache fresh(*field, test::optionsAcross(*field, 128));
  FieldCache banded(*field, test::optionsAcross(*field, 128));
  FieldCache scattered(*field, test::optionsAcross(*field, 128));
  for (FieldCache* cache : {&fresh, &banded, &scattered}) cache->setActiveLevels(levels);
  REQUIRE(test::fillBandsFromVertices(banded) > 0);
  std::mt19937_64 rng(98);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 4000; ++n) {
    const Vec3 p = test::surfacePoint(*field, std::size_t(n * 13) % field->meshDistance().mesh().triangles.size());
    scattered.sample(p + 3.0 * h * Vec3(u(rng), u(rng), u(rng)));
  }
  struct Ray {
    Vec3 origin, dir;
  };
  std::vector<Ray> rays;
  for (int r = 0; r < 200; ++r) {
    const Vec3 target = strokes[std::size_t(r * 7) % strokes.size()].pointsWorld.front() + 0.05 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 dir = ((target - c).normalized() * -1.0 + 0.8 * Vec3(u(rng), u(rng), u(rng))).normalized();
    rays.push_back({target - 1.5 * dir, dir});
  }
  int hits = 0;
  for (std::size_t r = 0; r < rays.size(); ++r)
    for (const double level : levels) {
      const SphereTraceResult a = fresh.traceLevel(rays[r].origin, rays[r].dir, level, 0.0, {});
      const SphereTraceResult b = banded.traceLevel(rays[r].origin, rays[r].dir, level, 0.0, {});
      // The scattered cache traces the rays in reverse order, so its fills differ again.
      const Ray& q = rays[rays.size() - 1 - r];
      const SphereTraceResult cr = scattered.traceLevel(q.origin, q.dir, level, 0.0, {});
      const SphereTraceResult ar = fresh.traceLevel(q.origin, q.dir, level, 0.0, {});
      INFO("ray " << r << " level " << level / h << " voxels: fresh " << (a.hit() ? a.t : -1.0) << ", banded "
                  << (b.hit() ? b.t : -1.0));
      REQUIRE(a.status == b.status);
      REQUIRE(ar.status == cr.status);
      if (a.hit()) {
        ++hits;
        CHECK(a.t == b.t);
        CHECK(a.sample.value == b.sample.value);
      }
      if (ar.hit()) {
        CHECK(ar.t == cr.t);
        CHECK(ar.sample.value == cr.sample.value);
      }
    }
  CHECK(hits > 200);
}
