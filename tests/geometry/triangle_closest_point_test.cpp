#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <Eigen/Geometry>
#include <random>

#include "geometry/triangle_closest_point.h"

using namespace overcoat;

namespace {

// Brute force: the closest of a dense barycentric sampling (n steps per edge). Every point
// of the triangle lies in one of the sampling's small triangles, whose edges are the big
// triangle's divided by n, so it is within (longest edge) / n of a sample: the analytic
// distance can exceed the sampled one by nothing and fall short of it by at most that.
double sampledDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int n) {
  double best = 1e300;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double u = double(i) / n, v = double(j) / n;
      best = std::min(best, (p - (a + u * (b - a) + v * (c - a))).norm());
    }
  return best;
}

// Barycentric coordinates (wa, wb, wc) of x in the plane of (a, b, c), by least squares on
// the two edge vectors (Cramer's rule on the 2x2 normal equations).
Vec3 barycentrics(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a, r = x - a;
  const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2), r1 = r.dot(e1), r2 = r.dot(e2);
  const double det = d11 * d22 - d12 * d12;
  const double v = (d22 * r1 - d12 * r2) / det, w = (d11 * r2 - d12 * r1) / det;
  return {1.0 - v - w, v, w};
}

}  // namespace

TEST_CASE("closest point on a triangle is the nearest point of the triangle", "[geometry]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0), u01(0.0, 1.0);
  const int n = 200;
  double worstPlane = 0.0, worstBary = 0.0, worstOptimality = 0.0, worstFeature = 0.0, worstSampleGap = 0.0;
  int faces = 0, edges = 0, vertices = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const Vec3 corner[3] = {a, b, c};
    const Vec3 normal = (b - a).cross(c - a).normalized();
    // A third of the queries in the triangle's plane (where vertex and edge regions meet
    // the face), the rest anywhere in the cube.
    Vec3 p(u(rng), u(rng), u(rng));
    if (trial % 3 == 0) p -= normal.dot(p - a) * normal;
    const TriangleClosestPoint cp = closestPointOnTriangle(p, a, b, c);
    const double scale = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm(), (p - a).norm()});
    INFO("trial " << trial << " feature " << static_cast<int>(cp.feature));

    // On the triangle: in its plane, barycentrics in [0, 1].
    const Vec3 w = barycentrics(cp.point, a, b, c);
    // Bounds: rounding, a few times the worst seen over these 600 queries (measured:
    // off the plane 2.9e-16, barycentrics 1.0e-14 outside [0, 1], optimality 1.4e-16,
    // feature 4.1e-14).
    worstPlane = std::max(worstPlane, std::abs(normal.dot(cp.point - a)) / scale);
    CHECK(std::abs(normal.dot(cp.point - a)) <= 1e-15 * scale);
    worstBary = std::max({worstBary, -w.minCoeff(), w.maxCoeff() - 1.0});
    CHECK(w.minCoeff() >= -1e-13);
    CHECK(w.maxCoeff() <= 1.0 + 1e-13);

    // The nearest point of a convex set: (p - cp) . (x - cp) <= 0 for every x of the
    // triangle, which (linear in x) holds iff it holds at the three corners.
    for (const Vec3& x : corner) {
      const double o = (p - cp.point).dot(x - cp.point) / (scale * scale);
      worstOptimality = std::max(worstOptimality, o);
      CHECK(o <= 1e-15);
    }

    // p - cp is normal to the feature that holds cp, and the barycentrics say it is that
    // feature: a face point has all three positive; an edge point has the opposite corner's
    // weight zero and p - cp normal to the edge; a vertex point is the corner.
    const Vec3 r = p - cp.point;
    const int k = static_cast<int>(cp.feature);
    double featureError = 0.0;
    if (cp.feature == TriangleFeature::Face) {
      ++faces;
      featureError = r.cross(normal).norm() / scale;
      CHECK(w.minCoeff() > 0.0);
    } else if (k >= 3) {
      ++edges;
      const int e = k - 3;
      const Vec3 edge = (corner[(e + 1) % 3] - corner[e]).normalized();
      featureError = std::max(std::abs(r.dot(edge)) / scale, std::abs(w[(e + 2) % 3]));
      CHECK(w[e] >= 0.0);
      CHECK(w[(e + 1) % 3] >= 0.0);
    } else {
      ++vertices;
      featureError = (cp.point - corner[k]).norm() / scale;
    }
    worstFeature = std::max(worstFeature, featureError);
    CHECK(featureError <= 1e-13);

    // And against brute force: no sample is closer, and the gap is within the sampling's
    // resolution (computed for this triangle, not a fixed slack).
    const double d = r.norm();
    const double sampled = sampledDistance(p, a, b, c, n);
    const double resolution = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()}) / n;
    worstSampleGap = std::max(worstSampleGap, (sampled - d) / resolution);
    CHECK(d <= sampled + 1e-12);
    CHECK(d >= sampled - resolution);
  }
  // Every kind of feature was exercised.
  CHECK(faces > 20);
  CHECK(edges > 20);
  CHECK(vertices > 20);
  INFO("worst: off the plane " << worstPlane << ", barycentric outside [0,1] " << worstBary << ", optimality " << worstOptimality << ", feature "
                                           << worstFeature << ", sample gap " << worstSampleGap << " of the resolution");
  CHECK(worstSampleGap <= 1.0);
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
