#include <catch2/catch.hpp>
#include <random>

#include "geometry/triangle_closest_point.h"

using namespace overcoat;

namespace {
// Brute force: the best of a dense barycentric sampling, then the analytic result must be
// at least as close.
double sampledDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  double best = 1e300;
  const int n = 200;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double u = double(i) / n, v = double(j) / n;
      best = std::min(best, (p - (a + u * (b - a) + v * (c - a))).norm());
    }
  return best;
}
}  // namespace

TEST_CASE("closest point on a triangle is the nearest point of the triangle", "[geometry]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const Vec3 p(u(rng), u(rng), u(rng));
    const TriangleClosestPoint cp = closestPointOnTriangle(p, a, b, c);
    const double d = (p - cp.point).norm();
    const double sampled = sampledDistance(p, a, b, c);
    REQUIRE(d <= sampled + 1e-12);
    REQUIRE(d >= sampled - 0.05);  // the sampling is within 1/200 of the triangle's size
  }
}

TEST_CASE("closest point reports the feature it lies on", "[geometry]") {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  CHECK(closestPointOnTriangle({0.2, 0.2, 1}, a, b, c).feature == TriangleFeature::Face);
  CHECK(closestPointOnTriangle({-1, -1, 0}, a, b, c).feature == TriangleFeature::Vertex0);
  CHECK(closestPointOnTriangle({2, -0.5, 0}, a, b, c).feature == TriangleFeature::Vertex1);
  CHECK(closestPointOnTriangle({-0.5, 2, 0}, a, b, c).feature == TriangleFeature::Vertex2);
  CHECK(closestPointOnTriangle({0.5, -1, 0}, a, b, c).feature == TriangleFeature::Edge0);
  CHECK(closestPointOnTriangle({1, 1, 0}, a, b, c).feature == TriangleFeature::Edge1);
  CHECK(closestPointOnTriangle({-1, 0.5, 0}, a, b, c).feature == TriangleFeature::Edge2);
  const TriangleClosestPoint e = closestPointOnTriangle({1, 1, 0.5}, a, b, c);
  CHECK((e.point - Vec3(0.5, 0.5, 0)).norm() < 1e-15);
}

TEST_CASE("degenerate triangles give a finite closest point on their edges", "[geometry]") {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);  // collinear
  const TriangleClosestPoint cp = closestPointOnTriangle({0.5, 1, 0}, a, b, c);
  CHECK(cp.point.allFinite());
  CHECK((cp.point - Vec3(0.5, 0, 0)).norm() < 1e-12);
  const TriangleClosestPoint same = closestPointOnTriangle({1, 1, 1}, a, a, a);
  CHECK((same.point - a).norm() == 0.0);
}

TEST_CASE("segment parameter is clamped to the segment", "[geometry]") {
  CHECK(closestParameterOnSegment({-1, 0, 0}, {0, 0, 0}, {1, 0, 0}) == 0.0);
  CHECK(closestParameterOnSegment({3, 1, 0}, {0, 0, 0}, {1, 0, 0}) == 1.0);
  CHECK(closestParameterOnSegment({0.25, 1, 0}, {0, 0, 0}, {1, 0, 0}) == Approx(0.25));
  CHECK(closestParameterOnSegment({5, 5, 5}, {1, 1, 1}, {1, 1, 1}) == 0.0);
}
