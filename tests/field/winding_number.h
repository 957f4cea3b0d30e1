#pragma once
// Generalized winding number of a closed mesh at p (Jacobson et al. 2013), brute force over
// all triangles: 1 inside, 0 outside. The sign reference that shares no code with the field.

#include <Eigen/Geometry>
#include <cmath>

#include "mesh/triangle_mesh.h"

namespace overcoat::test {

inline double windingNumber(const TriangleMesh& mesh, const Vec3& p) {
  double total = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - p, b = mesh.vertices[t[1]] - p, c = mesh.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    // Van Oosterom & Strackee solid angle.
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(num, den);
  }
  return total / (4.0 * M_PI);
}

}  // namespace overcoat::test
