#pragma once
// Closest point on a triangle to a query point, with the feature it lies on.
// Ericson, Real-Time Collision Detection, 5.1.5 (Voronoi regions of the triangle).

#include <cstdint>

#include "geometry/vec3.h"

namespace overcoat {

// Which feature of triangle (a, b, c) holds the closest point. Edge k joins corner k and
// corner (k+1) mod 3: Edge0 = ab, Edge1 = bc, Edge2 = ca.
enum class TriangleFeature : std::uint8_t { Vertex0, Vertex1, Vertex2, Edge0, Edge1, Edge2, Face };

struct TriangleClosestPoint {
  Vec3 point;               // same space as the inputs
  TriangleFeature feature;  // the feature whose relative interior holds `point`
};

// Closest point on triangle (a, b, c) to p. Degenerate triangles give a point on their
// edges or corners; the result is always finite for finite input.
TriangleClosestPoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                            const Vec3& c);

// Closest point on segment [a, b] to p, as the segment parameter in [0, 1].
inline double closestParameterOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return 0.0;
  const double t = (p - a).dot(ab) / len2;
  return t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
}

}  // namespace overcoat
