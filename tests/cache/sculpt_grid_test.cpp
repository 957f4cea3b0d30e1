// The cache's own evaluation of sculpt kernels (SculptGrid) against the field's brute force,
// and its fixed-point rounding against std::nearbyint.

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "cache/cell_interpolant.h"
#include "cache/leaf_store.h"
#include "cache/sculpt_grid.h"
#include "cache_fixtures.h"
#include "field/sculpt_index.h"

using namespace overcoat;

TEST_CASE("Fixed-point rounding is round half to even, as std::nearbyint, and clamps to int32", "[cache]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> wide(-3e9, 3e9), narrow(-40.0, 40.0);
  const auto reference = [](double x) {
    return static_cast<std::int32_t>(std::clamp(std::nearbyint(x), -2147483647.0, 2147483647.0));
  };
  for (int i = 0; i < 200000; ++i) {
    const double x = i % 2 ? wide(rng) : narrow(rng);
    REQUIRE(FixedPoint::round(x) == reference(x));
  }
  for (const double x : {0.5, 1.5, 2.5, -0.5, -1.5, -2.5, 1e-300, -0.0, 2147483646.5, 2147483647.5, -2147483647.5,
                         4.5e15, -4.5e15, 1e300, -1e300})
    CHECK(FixedPoint::round(x) == reference(x));
  CHECK(FixedPoint::round(2.5) == 2);
  CHECK(FixedPoint::round(-3.5) == -4);
}

TEST_CASE("The grid's sculpt kernels at a voxel match the field's brute force, one quantum per stroke at most",
          "[cache]") {
  auto field = test::loadTestField("sphere.obj");
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h = field->meshDistance().bounds().diagonal() / 64.0;
  // Overlapping strokes of 1 to 20 points (dabs, repeated points, sharp turns) around one spot.
  for (int n = 0; n < 40; ++n) {
    SculptStroke s;
    s.radius = (2.0 + 6.0 * (0.5 + 0.5 * u(rng))) * h;
    s.amplitude = 0.5 * s.radius * u(rng);
    const int points = 1 + static_cast<int>((0.5 + 0.5 * u(rng)) * 19.0);
    Vec3 p = Vec3(0.6, 0.2, 0.1) + 4.0 * h * Vec3(u(rng), u(rng), u(rng));
    for (int i = 0; i < points; ++i) {
      s.pointsWorld.push_back(p);
      if (i % 7 != 3) p += 1.5 * h * Vec3(u(rng), u(rng), u(rng));  // now and then a repeated point
    }
    field->addSculpt(s);
  }
  VoxelLattice lattice;
  lattice.h = h;
  lattice.invH = 1.0 / h;
  lattice.originWorld = Vec3(0.6, 0.2, 0.1) - Vec3::Constant(2048.0 * h);
  const FixedPoint fixed{h / 65536.0};
  SculptGrid grid(*field, lattice, fixed, 0.0);
  LeafStore leaves;
  REQUIRE(grid.sync(leaves).kernelsApplied == 40);
  REQUIRE(grid.gridKernels() == 40);

  int checked = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 pWorld = Vec3(0.6, 0.2, 0.1) + 16.0 * h * Vec3(u(rng), u(rng), u(rng));
    Cell c;
    REQUIRE(lattice.locate(pWorld, c));
    const std::uint64_t key = leafKeyOfVoxel(c.i[0], c.i[1], c.i[2]);
    CacheLeaf* leaf = leaves.find(key);
    if (!leaf) {
      leaf = leaves.insert(key);
      grid.refreshLeaf(*leaf);
    }
    VoxelSample s{0, {0, 0, 0}};
    grid.subtractGridKernels(pWorld, *leaf, s);
    std::int64_t value = 0, gradient[3] = {0, 0, 0};
    int contributing = 0;
    for (const SculptStroke& stroke : field->sculpts()) {
      const SculptContribution e = sculptStrokeContribution(pWorld, stroke);
      if (!e.inside) continue;
      ++contributing;
      value += fixed.value(e.value);
      for (int k = 0; k < 3; ++k) gradient[k] += FixedPoint::gradient(e.gradient[k]);
    }
    INFO("point " << i << ", " << contributing << " strokes hold it");
    REQUIRE(std::abs(-std::int64_t(s.value) - value) <= contributing);
    for (int k = 0; k < 3; ++k) REQUIRE(std::abs(-std::int64_t(s.gradient[k]) - gradient[k]) <= contributing);
    checked += contributing > 0;
  }
  CHECK(checked > 1000);
}
