#include "geometry/triangle_closest_point.h"

namespace overcoat {

TriangleClosestPoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                            const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, TriangleFeature::Vertex0};

  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, TriangleFeature::Vertex1};

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, TriangleFeature::Edge0};
  }

  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, TriangleFeature::Vertex2};

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, TriangleFeature::Edge2};
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), TriangleFeature::Edge1};
  }

  const double denom = va + vb + vc;
  if (!(denom > 0.0)) {
    // Degenerate (zero-area) triangle that fell through the edge tests: take the
    // nearest of its three edges.
    const Vec3 e[3][2] = {{a, b}, {b, c}, {c, a}};
    TriangleClosestPoint best{a, TriangleFeature::Vertex0};
    double bestD2 = (p - a).squaredNorm();
    for (int k = 0; k < 3; ++k) {
      const Vec3 q = e[k][0] + closestParameterOnSegment(p, e[k][0], e[k][1]) * (e[k][1] - e[k][0]);
      const double d2q = (p - q).squaredNorm();
      if (d2q < bestD2) {
        bestD2 = d2q;
        best = {q, static_cast<TriangleFeature>(3 + k)};
      }
    }
    return best;
  }
  const double v = vb / denom, w = vc / denom;
  return {a + ab * v + ac * w, TriangleFeature::Face};
}

}  // namespace overcoat
