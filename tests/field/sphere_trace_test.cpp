#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <catch2/catch.hpp>
#include <random>

#include "field/proxy_field.h"
#include "field/sphere_trace.h"
#include "sanitized_build.h"
#include "sculpt_fixtures.h"
#include "test_meshes.h"

using namespace overcoat;

namespace {

// Reference: fixed small steps along the ray, then bisection of the first sign change of
// f - level. Returns a negative value when no crossing is seen.
double firstCrossingByBisection(const CanvasField& field, const Vec3& o, const Vec3& d, double level, double tMax,
                                double h) {
  double tPrev = 0.0;
  double fPrev = field.sample(o).value - level;
  for (double t = h; t <= tMax; t += h) {
    const double f = field.sample(o + t * d).value - level;
    if ((f <= 0.0) != (fPrev <= 0.0)) {
      double lo = tPrev, hi = t;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double fm = field.sample(o + mid * d).value - level;
        ((fm <= 0.0) == (fPrev <= 0.0) ? lo : hi) = mid;
      }
      return lo;
    }
    tPrev = t;
    fPrev = f;
  }
  return -1.0;
}

}  // namespace

TEST_CASE("sphere tracing never steps past the level (10,000 rays, 1,000 sanitized, 300 sculpt strokes)", "[field][trace]") {
  ProxyField field(test::loadTestMesh("sphere.obj"));
  for (const SculptStroke& s : test::randomSculpts(300, 42, 0.25)) field.addSculpt(s);

  const int rays = test::sanitizedCount(10000);
  std::vector<Vec3> origins(rays), dirs(rays);
  std::vector<double> levels(rays);
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double levelChoices[] = {-0.2, -0.05, 0.0, 0.05, 0.2};
  for (int i = 0; i < rays; ++i) {
    origins[i] = 3.0 * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    // Aim at the sphere, many of them grazing its silhouette.
    const Vec3 target = (0.5 + 0.8 * u(rng)) * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    dirs[i] = (target - origins[i]).normalized();
    levels[i] = levelChoices[rng() % 5];
  }

  std::atomic<int> hits{0}, passed{0}, missedCrossing{0}, stepLimits{0};
  tbb::parallel_for(0, rays, [&](int i) {
    const SphereTraceResult r = sphereTrace(field, origins[i], dirs[i], levels[i]);
    const double ref = firstCrossingByBisection(field, origins[i], dirs[i], levels[i], 6.0, 0.004);
    if (r.hit()) {
      ++hits;
      // The hit is on the level and never beyond the first crossing the reference sees.
      if (std::abs(field.sample(origins[i] + r.t * dirs[i]).value - levels[i]) > 1e-6) ++passed;
      if (ref >= 0.0 && r.t > ref + 1e-7) ++passed;
    } else if (r.status == SphereTraceStatus::StepLimit) {
      ++stepLimits;
    } else if (ref >= 0.0) {
      ++missedCrossing;
    }
  });
  INFO("hits " << hits << ", step limits " << stepLimits);
  CHECK(passed == 0);          // no hit off the level or past the first crossing
  CHECK(missedCrossing == 0);  // no crossing reported as a miss
  CHECK(stepLimits < rays / 200);
  CHECK(hits > rays / 2);
}

TEST_CASE("sphere tracing finds thin shells and grazing hits on an unsculpted proxy", "[field][trace]") {
  ProxyField field(test::loadTestMesh("sphere.obj"));
  // Head-on: the unit icosphere's front is about 2 units away.
  const SphereTraceResult r = sphereTrace(field, {0, 0, 3}, {0, 0, -1}, 0.0);
  REQUIRE(r.hit());
  CHECK(r.t == Approx(2.0).epsilon(0.01));
  // Offset level 0.3: hit earlier by 0.3.
  const SphereTraceResult off = sphereTrace(field, {0, 0, 3}, {0, 0, -1}, 0.3);
  REQUIRE(off.hit());
  CHECK(r.t - off.t == Approx(0.3).epsilon(1e-3));
  // Negative level, inside the solid.
  const SphereTraceResult inner = sphereTrace(field, {0, 0, 3}, {0, 0, -1}, -0.5);
  REQUIRE(inner.hit());
  CHECK(inner.t - r.t == Approx(0.5).epsilon(0.02));
  // A ray that passes outside: a miss, quickly.
  const SphereTraceResult miss = sphereTrace(field, {0, 2, 3}, {0, 0, -1}, 0.0);
  CHECK(miss.status == SphereTraceStatus::Miss);
  // Origin inside the level: the first crossing is where the ray leaves it.
  const SphereTraceResult fromInside = sphereTrace(field, {0, 0, 0}, {0, 0, 1}, 0.0);
  REQUIRE(fromInside.hit());
  CHECK(fromInside.t == Approx(0.99).epsilon(0.02));
  // A thin level: the shell between two close spheres is found, not stepped over, 1e-4
  // in front of the surface along its normal there (the ray hits a vertex head-on, cos = 1;
  // measured 3e-11 tol off 1e-4, bounded by the two hits' tolerances).
  const SphereTraceResult shell = sphereTrace(field, {0, 0, 3}, {0, 0, -1}, 1e-4);
  REQUIRE(shell.hit());
  const double tol = 1e-7 * field.bounds().diagonal();  // sphereTrace's default hit tolerance
  const double cosine = std::abs(r.sample.gradient.z());
  CHECK(std::abs((r.t - shell.t) * cosine - 1e-4) <= 2.0 * tol);
}

TEST_CASE("sphere tracing a thin slab: head-on and grazing rays stop at each shell, none steps through",
          "[field][trace]") {
  // The box squashed to a slab 0.002 thick: its top face at z = h.
  const double h = 1e-3;
  TriangleMesh slab = test::loadTestMesh("box.obj");
  for (Vec3& v : slab.vertices) v.z() *= h;
  const ProxyField field(slab);
  const double tol = 1e-7 * field.bounds().diagonal();  // the default hit tolerance, in f

  // Levels above, on, and inside the slab (-0.9 h: a sheet 0.2 h thin); each crossing of
  // the top face's level l is at height h + l. Below -h there is nothing to hit.
  const double levels[] = {1e-4, 0.0, -0.5 * h, -0.9 * h};
  for (const double degrees : {90.0, 2.0, 1.0}) {
    INFO(degrees << " degrees to the slab");
    const double theta = degrees * M_PI / 180.0;
    const Vec3 d(std::cos(theta), 0.0, -std::sin(theta));
    // Aimed to cross z = h at (0.1, 0.2), 3 units along the ray.
    const Vec3 o = Vec3(0.1, 0.2, h) - 3.0 * d;
    std::vector<double> hits;
    for (const double level : levels) {
      INFO("level " << level);
      const SphereTraceResult r = sphereTrace(field, o, d, level);
      REQUIRE(r.hit());
      // f changes by sin(theta) per unit along the ray, so a hit within tol of the level
      // is within tol / sin(theta) of the crossing. (Measured: head-on 2e-9 of that; grazing
      // 0.97 to 0.998 of it, since the trace stops as soon as it is within tol, and in 66 to
      // 229 steps at 2 degrees, 132 to 460 at 1 degree, of the 1,024 allowed.)
      const double expected = 3.0 - level / std::sin(theta);
      CHECK(std::abs(r.t - expected) <= tol / std::sin(theta) + 1e-12);
      hits.push_back(r.t);
    }
    // The shell 1e-4 above the slab is hit 1e-4 / sin(theta) before the surface (2.9 mm at
    // 2 degrees, 5.7 mm at 1 degree), the levels inside after it, in order.
    CHECK(std::abs((hits[1] - hits[0]) - 1e-4 / std::sin(theta)) <= 2.0 * tol / std::sin(theta) + 1e-12);
    CHECK(std::abs((hits[2] - hits[1]) - 0.5 * h / std::sin(theta)) <= 2.0 * tol / std::sin(theta) + 1e-12);
    CHECK(hits[3] > hits[2]);
    CHECK(!sphereTrace(field, o, d, -1.1 * h).hit());  // a miss, or the step limit inside the sheet
  }
}

TEST_CASE("sphere tracing respects its step limit", "[field][trace]") {
  ProxyField field(test::loadTestMesh("sphere.obj"));
  SphereTraceOptions options;
  options.maxSteps = 1;
  const SphereTraceResult r = sphereTrace(field, {0, 0, 30}, {0, 0, -1}, 0.0, 0.0, options);
  CHECK(r.status == SphereTraceStatus::StepLimit);
  CHECK(r.steps == 1);
}
