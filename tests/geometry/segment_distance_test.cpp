// Segment-to-segment distance against a brute force over a fine grid of both parameters,
// refined around its best cell, on random, parallel, touching and degenerate segments.

#include <catch2/catch.hpp>
#include <random>

#include "geometry/segment_distance.h"

using namespace overcoat;

namespace {

double bruteForceDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const auto at = [](const Vec3& a, const Vec3& b, double u) { return a + u * (b - a); };
  double best = std::numeric_limits<double>::infinity(), bs = 0.0, bt = 0.0;
  constexpr int n = 200;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double d = (at(p0, p1, double(i) / n) - at(q0, q1, double(j) / n)).norm();
      if (d < best) best = d, bs = double(i) / n, bt = double(j) / n;
    }
  // Refine in the best cell's neighbourhood.
  for (int i = -100; i <= 100; ++i)
    for (int j = -100; j <= 100; ++j) {
      const double s = std::clamp(bs + i * 1e-4, 0.0, 1.0), t = std::clamp(bt + j * 1e-4, 0.0, 1.0);
      best = std::min(best, (at(p0, p1, s) - at(q0, q1, t)).norm());
    }
  return best;
}

}  // namespace

TEST_CASE("segment distance matches a brute force", "[geometry][segment]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto random = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  for (int k = 0; k < 60; ++k) {
    Vec3 p0 = random(), p1 = random(), q0 = random(), q1 = random();
    if (k % 6 == 1) q1 = q0 + (p1 - p0) * 0.7;         // parallel
    if (k % 6 == 2) q0 = p0 + 0.3 * (p1 - p0);         // touching
    if (k % 6 == 3) p1 = p0;                           // a point and a segment
    if (k % 6 == 4) p1 = p0, q1 = q0;                  // two points
    if (k % 6 == 5) q0 = p1 + Vec3(0, 0, 0.2), q1 = q0 + (p1 - p0);  // collinear-ish, past the end
    if (k % 12 == 7) q1 = q0 + (p1 - p0) + Vec3(1e-9, -1e-9, 2e-9);  // nearly parallel
    if (k % 12 == 9) p1 = p0 + Vec3(1e-7, 0, 0);                     // tiny
    const double fast = segmentSegmentDistance(p0, p1, q0, q1);
    const double slow = bruteForceDistance(p0, p1, q0, q1);
    INFO("case " << k);
    CHECK(fast == Approx(slow).margin(1e-5));
    CHECK(fast <= slow + 1e-8);  // never more than a point pair it could have found, to rounding
    CHECK(segmentSegmentDistance(q0, q1, p0, p1) == Approx(fast).margin(1e-12));
  }
}
