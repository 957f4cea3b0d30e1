#pragma once
// Generalized winding number of a triangle soup (Jacobson et al. 2013): the solid angle the
// triangles subtend at p over 4 pi; 1 inside a closed outward surface, 0 outside, and in
// between where the surface has holes. Evaluated hierarchically (Barill et al. 2018, "Fast
// Winding Numbers for Soups and Clouds"): a cluster of triangles seen from farther than
// `accuracy` times its radius counts by its multipole expansion to third order, nearer ones triangle by
// triangle. The sign of open and multi-part proxies comes from it (field/sign_method.h).

#include <cstdint>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace overcoat {

struct WindingNumberSample {
  double value = 0.0;
  Vec3 gradient = Vec3::Zero();  // d value / d p, per world unit
};

class FastWindingNumber {
 public:
  // Over the listed triangles of `mesh` (all of them when the list is empty). The mesh must
  // outlive this object.
  explicit FastWindingNumber(const TriangleMesh& mesh, std::vector<std::uint32_t> triangles = {},
                             double accuracy = 2.0);

  // The winding number at pWorld and its gradient (of the same expansion).
  WindingNumberSample evaluate(const Vec3& pWorld) const;
  // The same value alone, at about half the cost.
  double value(const Vec3& pWorld) const;

  std::size_t nodeCount() const { return nodes_.size(); }

 private:
  struct Node {
    Vec3 centre = Vec3::Zero();       // area-weighted centroid of its triangles
    double radius = 0.0;              // to the farthest corner from `centre`
    Vec3 normalArea = Vec3::Zero();   // sum of area * unit normal: the dipole
    Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();  // sum of area * normal (centroid - centre)^T
    Eigen::Matrix3d second[3] = {Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};
    // second[i] = integral of normal_i (x - centre)(x - centre)^T; its traces, summed two ways
    Vec3 secondInner = Vec3::Zero(), secondTrace = Vec3::Zero();
    std::uint32_t first = 0, count = 0;                // its range of order_ when a leaf
    std::uint32_t left = 0, right = 0;                 // children when count == 0
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count);
  template <bool kGradient>
  WindingNumberSample traverse(const Vec3& p) const;
  template <bool kGradient>
  void addTriangle(const Vec3& p, std::uint32_t tri, WindingNumberSample& out) const;

  const TriangleMesh& mesh_;
  std::vector<std::uint32_t> order_;  // triangles, grouped by leaf
  std::vector<Vec3> centroid_;        // per triangle of the mesh, at build time only
  std::vector<Node> nodes_;
  double accuracy_;
};

}  // namespace overcoat
