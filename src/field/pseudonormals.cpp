#include "field/pseudonormals.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace overcoat {
namespace {

Vec3 normalizedOrZero(const Vec3& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec3(v / n) : Vec3::Zero();
}

// Interior angle at corner a of triangle (a, b, c), radians.
double cornerAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

Pseudonormals computePseudonormals(const TriangleMesh& mesh) {
  const std::size_t nt = mesh.triangles.size();
  Pseudonormals pn;
  pn.face.resize(nt);
  pn.edge.assign(3 * nt, Vec3::Zero());
  pn.vertex.assign(mesh.vertices.size(), Vec3::Zero());

  for (std::size_t t = 0; t < nt; ++t) {
    const Vec3 a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    pn.face[t] = normalizedOrZero((b - a).cross(c - a));
    if (pn.face[t].isZero()) continue;
    const Vec3 corners[3] = {a, b, c};
    for (int k = 0; k < 3; ++k)
      pn.vertex[mesh.triangles[t][k]] +=
          cornerAngle(corners[k], corners[(k + 1) % 3], corners[(k + 2) % 3]) * pn.face[t];
  }
  for (Vec3& n : pn.vertex) n = normalizedOrZero(n);

  // Edge pseudonormal: sum of the normals of the faces sharing the undirected edge.
  struct EdgeRef {
    std::uint32_t lo, hi;
    std::uint32_t slot;  // 3*t+k
  };
  std::vector<EdgeRef> refs;
  refs.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      refs.push_back({std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(3 * t + k)});
    }
  std::sort(refs.begin(), refs.end(), [](const EdgeRef& x, const EdgeRef& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi;
  });
  for (std::size_t i = 0; i < refs.size();) {
    std::size_t j = i;
    Vec3 sum = Vec3::Zero();
    while (j < refs.size() && refs[j].lo == refs[i].lo && refs[j].hi == refs[i].hi)
      sum += pn.face[refs[j++].slot / 3];
    const Vec3 n = normalizedOrZero(sum);
    for (std::size_t k = i; k < j; ++k) pn.edge[refs[k].slot] = n;
    i = j;
  }
  return pn;
}

}  // namespace overcoat
