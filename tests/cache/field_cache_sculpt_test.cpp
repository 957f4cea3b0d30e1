// A sculpt stroke invalidates exactly the leaves its support touches.

#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "cache/band_points.h"
#include "cache_fixtures.h"
#include "field/sculpt_kernel.h"

using namespace overcoat;

namespace {

// Does the leaf's box of voxel centres meet the box?
bool touches(const CachedLeaf& leaf, const Aabb& box) {
  return (leaf.voxelCentresWorld.lo.array() <= box.hi.array()).all() &&
         (leaf.voxelCentresWorld.hi.array() >= box.lo.array()).all();
}

// The exact field at the leaf's voxel centres, as the cache stores it (float).
std::vector<float> exactLeafValues(const ProxyField& field, const CachedLeaf& leaf, double h) {
  std::vector<float> v(512);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k)
        v[i * 64 + j * 8 + k] = static_cast<float>(field.sample(leaf.voxelCentresWorld.lo + h * Vec3(i, j, k)).value);
  return v;
}

}  // namespace

TEST_CASE("after a sculpt, leaves in its support hold sculpted values and the others are untouched",
          "[cache][sculpt]") {
  auto field = test::loadTestField("sphere.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 96));
  const double h = cache.voxelSize();
  // Fill the whole zero band.
  cache.fillBands(field->meshDistance().mesh().vertices);
  const std::vector<CachedLeaf> before = cache.residentLeaves(true);
  REQUIRE(before.size() > 100);

  // An outward bump on the side facing +x.
  const Vec3 centre = field->bounds().center();
  SculptStroke stroke;
  const Vec3 a = centre + Vec3(1.0, 0.0, 0.0), b = centre + Vec3(0.95, 0.3, 0.0);
  stroke.pointsWorld = {a, b};
  stroke.radius = 0.25;
  stroke.amplitude = field->amplitudeForHeight(stroke.pointsWorld, 6.0 * h);
  REQUIRE(stroke.amplitude > 0.0);  // outward
  field->addSculpt(stroke);
  cache.invalidate(stroke.supportBounds());

  std::size_t inside = 0, outside = 0;
  const std::vector<CachedLeaf> afterLeaves = cache.residentLeaves(true);
  std::map<std::uint64_t, const CachedLeaf*> after;
  for (const CachedLeaf& leaf : afterLeaves) after[leaf.fillSerial] = &leaf;
  for (const CachedLeaf& leaf : before) {
    const auto kept = after.find(leaf.fillSerial);
    if (touches(leaf, stroke.supportBounds())) {
      ++inside;
      CHECK(kept == after.end());  // dropped
    } else {
      ++outside;
      REQUIRE(kept != after.end());  // the same fill, the same values
      CHECK(kept->second->values == leaf.values);
    }
  }
  CHECK(inside > 0);
  CHECK(outside > inside);
  CHECK(cache.stats().leavesInvalidated == inside);
  CHECK(cache.residentLeaves(false).size() == outside);

  // The next queries refill the support with the sculpted field.
  const std::vector<Vec3> probes = {a, b, 0.5 * (a + b), a + Vec3(0.0, 0.1, 0.05)};
  std::vector<Vec3> nearSurface;
  for (const Vec3& p : probes) {
    // Move onto the sculpted surface along the gradient (one Newton step is close enough).
    const FieldSample s = field->sample(p);
    nearSurface.push_back(p - s.value * s.gradient / s.gradient.squaredNorm());
  }
  std::vector<FieldSample> cached;
  cache.sampleBatch(nearSurface, cached);
  for (std::size_t i = 0; i < nearSurface.size(); ++i)
    CHECK(std::abs(cached[i].value - field->sample(nearSurface[i]).value) <= cache.toleranceVoxels() * h);
  std::size_t refilled = 0;
  for (const CachedLeaf& leaf : cache.residentLeaves(true)) {
    if (!touches(leaf, stroke.supportBounds())) continue;
    ++refilled;
    CHECK(leaf.values == exactLeafValues(*field, leaf, h));  // sculpted values, exactly
  }
  CHECK(refilled > 0);

  // Undo: remove the stroke, invalidate again, and the cache agrees with the unsculpted field.
  field->removeLastSculpt();
  cache.invalidate(stroke.supportBounds());
  cache.sampleBatch(nearSurface, cached);
  for (std::size_t i = 0; i < nearSurface.size(); ++i)
    CHECK(std::abs(cached[i].value - field->sample(nearSurface[i]).value) <= cache.toleranceVoxels() * h);
}

TEST_CASE("the band follows a sculpted surface that moved out of the old band", "[cache][sculpt]") {
  auto field = test::loadTestField("sphere.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 96));
  const double h = cache.voxelSize();
  const Vec3 centre = field->bounds().center(), top = centre + Vec3(0.0, 0.0, 1.0);
  // Query well outside the sphere first: rejected (outside the band), answered exactly.
  const Vec3 probe = top + Vec3(0.0, 0.0, 12.0 * h);
  CHECK(cache.sample(probe).value == field->sample(probe).value);
  CHECK(cache.stats().exactFallbacks == 1);

  // A big outward bump puts the surface at the probe: f(probe) = 12h - K C(12h, R) = 0.
  SculptStroke stroke;
  stroke.pointsWorld = {top};
  stroke.radius = 0.8;
  stroke.amplitude = 12.0 * h / sculptKernel(12.0 * h, stroke.radius);
  field->addSculpt(stroke);
  cache.invalidate(stroke.supportBounds());
  REQUIRE(std::abs(field->sample(probe).value) < 3.0 * h);
  const FieldSample s = cache.sample(probe);
  CHECK(cache.stats().leavesFilled > 0);
  CHECK(std::abs(s.value - field->sample(probe).value) <= cache.toleranceVoxels() * h);

  // And the sculpted band, sampled at random, is as accurate as an unsculpted one.
  const BandPoints band = sampleBandPoints(*field, 0.0, 3.0 * h, 1000, 21);
  std::vector<FieldSample> cached;
  cache.sampleBatch(band.pointsWorld, cached);
  std::vector<double> err;
  for (std::size_t i = 0; i < cached.size(); ++i) err.push_back(std::abs(cached[i].value - band.samples[i].value) / h);
  std::sort(err.begin(), err.end());
  CHECK(err[err.size() * 99 / 100] <= cache.toleranceVoxels());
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
}
