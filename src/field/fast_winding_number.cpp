#include "field/fast_winding_number.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "util/error.h"

namespace overcoat {
namespace {

constexpr std::uint32_t kLeafTriangles = 8;
constexpr double kInvFourPi = 1.0 / (4.0 * M_PI);

}  // namespace

FastWindingNumber::FastWindingNumber(const TriangleMesh& mesh, std::vector<std::uint32_t> triangles, double accuracy)
    : mesh_(mesh), order_(std::move(triangles)), accuracy_(accuracy) {
  if (!(accuracy > 1.0)) throw ArgumentError("FastWindingNumber", "accuracy must exceed 1 (a cluster's radius)");
  if (order_.empty()) {
    order_.resize(mesh.triangles.size());
    std::iota(order_.begin(), order_.end(), 0u);
  }
  if (order_.empty()) throw ArgumentError("FastWindingNumber", "no triangles");
  centroid_.resize(mesh.triangles.size());
  for (const std::uint32_t t : order_) centroid_[t] = (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
  nodes_.reserve(2 * (order_.size() / kLeafTriangles + 1));
  build(0, static_cast<std::uint32_t>(order_.size()));
  centroid_.clear();
  centroid_.shrink_to_fit();
}

std::uint32_t FastWindingNumber::build(std::uint32_t first, std::uint32_t count) {
  const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  double area = 0.0;
  Vec3 weighted = Vec3::Zero();
  Aabb box;
  for (std::uint32_t k = first; k < first + count; ++k) {
    const std::uint32_t t = order_[k];
    const Vec3 n2 = (mesh_.corner(t, 1) - mesh_.corner(t, 0)).cross(mesh_.corner(t, 2) - mesh_.corner(t, 0));
    const double a = 0.5 * n2.norm();
    area += a;
    weighted += a * centroid_[t];
    node.normalArea += 0.5 * n2;
    box.extend(centroid_[t]);
  }
  // Degenerate clusters (zero area) are centred on their centroids' box.
  node.centre = area > 0.0 ? Vec3(weighted / area) : box.center();
  for (std::uint32_t k = first; k < first + count; ++k) {
    const std::uint32_t t = order_[k];
    const Vec3 n2 = (mesh_.corner(t, 1) - mesh_.corner(t, 0)).cross(mesh_.corner(t, 2) - mesh_.corner(t, 0));
    const Vec3 an = 0.5 * n2;
    node.moment += an * (centroid_[t] - node.centre).transpose();
    // The integral of (x - centre)(x - centre)^T over the triangle is area / 12 times the sum
    // of its corners' outer products plus the outer product of their sum; times the unit
    // normal's component i, that is an[i] / 12 times the bracket.
    const Vec3 c0 = mesh_.corner(t, 0) - node.centre, c1 = mesh_.corner(t, 1) - node.centre,
               c2 = mesh_.corner(t, 2) - node.centre, sum = c0 + c1 + c2;
    const Eigen::Matrix3d spread =
        (c0 * c0.transpose() + c1 * c1.transpose() + c2 * c2.transpose() + sum * sum.transpose()) / 12.0;
    for (int i = 0; i < 3; ++i) node.second[i] += an[i] * spread;
    for (int c = 0; c < 3; ++c) node.radius = std::max(node.radius, (mesh_.corner(t, c) - node.centre).norm());
  }
  for (int i = 0; i < 3; ++i) {
    node.secondInner[i] = node.second[i].trace();
    for (int k = 0; k < 3; ++k) node.secondTrace[k] += node.second[i](i, k);
  }
  if (count <= kLeafTriangles) {
    node.first = first;
    node.count = count;
  } else {
    // Median split of the centroids along the box's longest axis.
    int axis = 0;
    const Vec3 extent = box.extent();
    if (extent.y() > extent[axis]) axis = 1;
    if (extent.z() > extent[axis]) axis = 2;
    const std::uint32_t half = count / 2;
    std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                     [&](std::uint32_t a, std::uint32_t b) { return centroid_[a][axis] < centroid_[b][axis]; });
    node.left = build(first, half);
    node.right = build(first + half, count - half);
  }
  nodes_[index] = node;
  return index;
}

// The exact solid angle of one triangle over 4 pi (Van Oosterom and Strackee) and its
// gradient, the field of a unit current around the triangle's edges.
template <bool kGradient>
void FastWindingNumber::addTriangle(const Vec3& p, std::uint32_t tri, WindingNumberSample& out) const {
  const Vec3 v[3] = {mesh_.corner(tri, 0) - p, mesh_.corner(tri, 1) - p, mesh_.corner(tri, 2) - p};
  const double l[3] = {v[0].norm(), v[1].norm(), v[2].norm()};
  if (l[0] == 0.0 || l[1] == 0.0 || l[2] == 0.0) return;  // on a corner: no defined angle
  const double num = v[0].dot(v[1].cross(v[2]));
  const double den = l[0] * l[1] * l[2] + v[0].dot(v[1]) * l[2] + v[1].dot(v[2]) * l[0] + v[2].dot(v[0]) * l[1];
  out.value += 2.0 * std::atan2(num, den) * kInvFourPi;
  if (!kGradient) return;
  for (int e = 0; e < 3; ++e) {
    const Vec3& a = v[e];
    const Vec3& b = v[(e + 1) % 3];
    const double la = l[e], lb = l[(e + 1) % 3];
    const double q = la * lb * (la * lb + a.dot(b));
    if (q > 0.0) out.gradient += (la + lb) / q * kInvFourPi * a.cross(b);
  }
}

WindingNumberSample FastWindingNumber::evaluate(const Vec3& p) const { return traverse<true>(p); }

double FastWindingNumber::value(const Vec3& p) const { return traverse<false>(p).value; }

template <bool kGradient>
WindingNumberSample FastWindingNumber::traverse(const Vec3& p) const {
  WindingNumberSample out;
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    const Vec3 r = node.centre - p;
    const double d2 = r.squaredNorm();
    if (d2 > accuracy_ * accuracy_ * node.radius * node.radius) {
      // Far: the dipole and the quadrupole of the cluster's normals at its centre.
      const double d = std::sqrt(d2), inv3 = 1.0 / (d2 * d), inv5 = inv3 / d2;
      const double nr = node.normalArea.dot(r);
      const double inv7 = inv5 / d2;
      // Third order: 1/2 sum S_ijk d_j d_k K_i(r), S symmetric in j, k.
      double cubic = 0.0;
      for (int i = 0; i < 3; ++i) cubic += r[i] * r.dot(node.second[i] * r);
      const double third = 0.5 * (-3.0 * (2.0 * node.secondTrace.dot(r) + node.secondInner.dot(r)) * inv5 + 15.0 * cubic * inv7);
      out.value += kInvFourPi * (nr * inv3 + node.moment.trace() * inv3 - 3.0 * r.dot(node.moment * r) * inv5 + third);
      if (!kGradient) continue;
      // The gradient in p is minus that in r, term by term.
      const double tr = node.moment.trace(), rtr = r.dot(node.moment * r);
      const Vec3 d2dr = -3.0 * tr * inv5 * r - 3.0 * inv5 * ((node.moment + node.moment.transpose()) * r) + 15.0 * rtr * inv7 * r;
      Vec3 cubicGradient;
      for (int m = 0; m < 3; ++m) {
        cubicGradient[m] = r.dot(node.second[m] * r);
        for (int i = 0; i < 3; ++i) cubicGradient[m] += 2.0 * r[i] * (node.second[i] * r)[m];
      }
      const double lin = 2.0 * node.secondTrace.dot(r) + node.secondInner.dot(r);
      const Vec3 d3dr = 0.5 * (-3.0 * inv5 * (2.0 * node.secondTrace + node.secondInner) + 15.0 * lin * inv7 * r +
                               15.0 * inv7 * cubicGradient - 105.0 * cubic * inv7 / d2 * r);
      out.gradient += kInvFourPi * (3.0 * nr * inv5 * r - inv3 * node.normalArea - d2dr - d3dr);
    } else if (node.count > 0) {
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k) addTriangle<kGradient>(p, order_[k], out);
    } else if (top + 2 <= 128) {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return out;
}

}  // namespace overcoat
