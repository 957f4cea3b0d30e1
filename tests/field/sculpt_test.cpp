#include <catch2/catch.hpp>
#include <limits>
#include <random>

#include "field/proxy_field.h"
#include "field/sculpt_index.h"
#include "field/sculpt_kernel.h"
#include "sculpt_fixtures.h"
#include "test_meshes.h"
#include "util/error.h"

using namespace overcoat;

TEST_CASE("sculpt kernel: C(0)=1, C(R)=0, and its derivative matches finite differences", "[field][sculpt]") {
  const double R = 0.7;
  CHECK(sculptKernel(0.0, R) == 1.0);
  CHECK(sculptKernel(R, R) == 0.0);
  CHECK(sculptKernel(2 * R, R) == 0.0);
  CHECK(sculptKernel(0.5 * R, R) == Approx(0.5));
  double steepest = 0.0;
  for (int i = 1; i < 1000; ++i) {
    const double r = R * i / 1000.0, h = 1e-7;
    const double fd = (sculptKernel(r + h, R) - sculptKernel(r - h, R)) / (2 * h);
    REQUIRE(sculptKernelDerivative(r, R) == Approx(fd).margin(1e-6));
    steepest = std::max(steepest, std::abs(fd));
  }
  CHECK(steepest <= sculptKernelLipschitz(R) * (1 + 1e-9));
  CHECK(steepest == Approx(sculptKernelLipschitz(R)).epsilon(1e-4));
}

TEST_CASE("the sculpt index agrees with evaluating every stroke", "[field][sculpt]") {
  const std::vector<SculptStroke> strokes = test::randomSculpts(400, 99);
  SculptIndex index(2.0 * std::sqrt(3.0) / 32.0);
  for (std::size_t i = 0; i < strokes.size(); ++i) index.add(static_cast<std::uint32_t>(i), strokes[i]);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.4, 1.4);
  for (int i = 0; i < 5000; ++i) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const SculptEvaluation fast = index.evaluate(p, strokes);
    const SculptEvaluation slow = SculptIndex::evaluateBruteForce(p, strokes);
    REQUIRE(fast.contributing == slow.contributing);
    REQUIRE(fast.value == Approx(slow.value).margin(1e-12));
    REQUIRE((fast.gradient - slow.gradient).norm() < 1e-12);
    REQUIRE(fast.lipschitz == Approx(slow.lipschitz).margin(1e-12));
    const SculptStepBound fastBound = index.stepBound(p, strokes);
    const SculptStepBound slowBound = SculptIndex::stepBoundBruteForce(p, strokes, index.holdMargin());
    REQUIRE(fastBound.lipschitz == Approx(slowBound.lipschitz).margin(1e-12));
    REQUIRE(fastBound.supportDistance <= slowBound.supportDistance + 1e-12);  // a lower bound
    // Far segments of holding strokes may lower it, but never below the hold margin.
    REQUIRE(fastBound.supportDistance >= std::min(slowBound.supportDistance, index.holdMargin()) - 1e-12);
  }
  // Points just inside and just outside a support's rim, where the index's per-segment
  // spheres must not drop a segment that reaches.
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, strokes.size() - 1);
  std::uniform_real_distribution<double> along(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const SculptStroke& s = strokes[pick(rng)];
    const std::size_t k = std::min<std::size_t>(s.pointsWorld.size() - 1, static_cast<std::size_t>(along(rng) * double(s.pointsWorld.size())));
    const Vec3 a = s.pointsWorld[k], b = s.pointsWorld[std::min(k + 1, s.pointsWorld.size() - 1)];
    const Vec3 onSegment = a + along(rng) * (b - a);
    const Vec3 dir = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Vec3 p = onSegment + dir * s.radius * (i % 2 ? 1.0 - 1e-7 : 1.0 + 1e-7);
    const SculptEvaluation fast = index.evaluate(p, strokes);
    const SculptEvaluation slow = SculptIndex::evaluateBruteForce(p, strokes);
    REQUIRE(fast.contributing == slow.contributing);
    REQUIRE(fast.value == Approx(slow.value).margin(1e-12));
  }
  // Along each segment's axis beyond its ends, where the sphere round the segment touches
  // the support: the tightest case for its reach.
  for (std::size_t id = 0; id < strokes.size(); ++id) {
    const SculptStroke& s = strokes[id];
    for (std::size_t k = 0; k + 1 < s.pointsWorld.size(); ++k) {
      const Vec3 a = s.pointsWorld[k], b = s.pointsWorld[k + 1];
      if ((b - a).norm() == 0.0) continue;
      const Vec3 axis = (b - a).normalized();
      for (const double f : {1.0 - 1e-9, 1.0 + 1e-9})
        for (const Vec3& p : {Vec3(b + f * s.radius * axis), Vec3(a - f * s.radius * axis)}) {
          const SculptEvaluation fast = index.evaluate(p, strokes);
          const SculptEvaluation slow = SculptIndex::evaluateBruteForce(p, strokes);
          REQUIRE(fast.contributing == slow.contributing);
          REQUIRE(fast.value == Approx(slow.value).margin(1e-12));
        }
    }
  }
}

TEST_CASE("the sculpted field's gradient matches its finite differences", "[field][sculpt]") {
  ProxyField field(test::loadTestMesh("sphere.obj"));
  for (const SculptStroke& s : test::randomSculpts(200, 7)) field.addSculpt(s);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.6, 1.4);
  int compared = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p = u(rng) * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const double h = 1e-6;
    Vec3 fd;
    for (int k = 0; k < 3; ++k)
      fd[k] = (field.sample(p + h * Vec3::Unit(k)).value - field.sample(p - h * Vec3::Unit(k)).value) / (2 * h);
    // The sphere's medial axis is its centre, far from these points; the proxy mesh's
    // faceting makes f_P's gradient jump only across closest-feature changes.
    const Vec3 g = field.sample(p).gradient;
    if ((fd - g).norm() > 1e-3) {
      const Vec3 c = field.meshDistance().query(p).closestPoint;
      const Vec3 cPlus = field.meshDistance().query(p + 1e-5 * Vec3::Ones()).closestPoint;
      REQUIRE((c - cPlus).norm() > 1e-4);  // only allowed across a feature seam
      continue;
    }
    ++compared;
  }
  CHECK(compared > 1900);
}

TEST_CASE("a sculpt stroke with a chosen height moves the surface by about that height", "[field][sculpt]") {
  for (double height : {0.1, -0.1, 0.05}) {
    INFO("height " << height);
    ProxyField field(test::loadTestMesh("sphere.obj"));
    const Vec3 top = field.meshDistance().query({0, 0, 2}).closestPoint;
    SculptStroke s;
    s.pointsWorld = {top};
    s.radius = 0.4;
    s.amplitude = field.amplitudeForHeight(s.pointsWorld, height);
    field.addSculpt(s);
    // Find the zero crossing along the outward normal through the stroke.
    double lo = -0.5, hi = 0.5;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (field.sample(top + mid * Vec3::UnitZ()).value < 0.0 ? lo : hi) = mid;
    }
    // The kernel falls off along the normal too: the surface rises to h = K C(h, R).
    CHECK(lo == Approx(s.amplitude * sculptKernel(std::abs(lo), s.radius)).margin(1e-3));
    CHECK(lo == Approx(height).margin(0.15 * std::abs(height)));
    // Sculpting again, on the raised surface, moves it by about the same height again.
    SculptStroke again = s;
    again.pointsWorld = {top + lo * Vec3::UnitZ()};
    again.amplitude = field.amplitudeForHeight(again.pointsWorld, height);
    field.addSculpt(again);
    double lo2 = -1.0, hi2 = 1.0;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo2 + hi2);
      (field.sample(top + mid * Vec3::UnitZ()).value < 0.0 ? lo2 : hi2) = mid;
    }
    CHECK(lo2 - lo == Approx(lo).margin(0.15 * std::abs(height)));
    field.removeLastSculpt();
    CHECK(field.sample(top + lo * Vec3::UnitZ()).value == Approx(0.0).margin(1e-9));
  }
}

TEST_CASE("bad sculpt strokes are refused", "[field][sculpt]") {
  ProxyField field(test::loadTestMesh("sphere.obj"));
  SculptStroke s;
  s.pointsWorld = {{0, 0, 1}};
  s.radius = 0.0;
  CHECK_THROWS_AS(field.addSculpt(s), ArgumentError);
  CHECK_THROWS_WITH(field.addSculpt(s), Catch::Contains("radius must be positive and finite"));
  s.radius = 0.1;
  s.pointsWorld = {{0, 0, std::nan("")}};
  CHECK_THROWS_AS(field.addSculpt(s), ArgumentError);
  CHECK_THROWS_WITH(field.addSculpt(s), Catch::Contains("non-finite point"));
  s.pointsWorld.clear();
  CHECK_THROWS_AS(field.addSculpt(s), ArgumentError);
  CHECK_THROWS_WITH(field.addSculpt(s), Catch::Contains("has no points"));
  s.pointsWorld = {{0, 0, 1}};
  s.amplitude = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(field.addSculpt(s), ArgumentError);
  CHECK_THROWS_WITH(field.addSculpt(s), Catch::Contains("amplitude must be finite"));
  CHECK(field.sculpts().empty());
}

TEST_CASE("strokes much larger than a cell are indexed separately and still evaluated", "[field][sculpt]") {
  std::vector<SculptStroke> strokes = test::randomSculpts(50, 13);
  SculptStroke big;
  big.pointsWorld = {{0, 0, 1}, {0, 1, 0}};
  big.radius = 1.5;  // 150 cells of 0.01
  big.amplitude = 0.2;
  strokes.push_back(big);
  SculptIndex index(0.01);
  for (std::size_t i = 0; i < strokes.size(); ++i) index.add(static_cast<std::uint32_t>(i), strokes[i]);
  CHECK(index.largeStrokeCount() >= 1);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.3, 1.3);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const SculptEvaluation fast = index.evaluate(p, strokes);
    const SculptEvaluation slow = SculptIndex::evaluateBruteForce(p, strokes);
    REQUIRE(fast.contributing == slow.contributing);
    REQUIRE(fast.value == Approx(slow.value).margin(1e-12));
    const SculptStepBound fb = index.stepBound(p, strokes);
    const SculptStepBound sb = SculptIndex::stepBoundBruteForce(p, strokes, index.holdMargin());
    REQUIRE(fb.lipschitz == Approx(sb.lipschitz).margin(1e-12));
    REQUIRE(fb.supportDistance <= sb.supportDistance + 1e-12);
  }
}
