#include "cgal_peer.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <cmath>
#include <vector>

namespace overcoat::bench {

using Kernel = CGAL::Simple_cartesian<double>;
using Triangle = Kernel::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

struct CgalClosestPoint::Impl {
  std::vector<Triangle> triangles;
  Tree tree;
};

CgalClosestPoint::CgalClosestPoint(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  const auto point = [&](std::uint32_t v) {
    const Vec3& p = mesh.vertices[v];
    return Kernel::Point_3(p.x(), p.y(), p.z());
  };
  for (const auto& t : mesh.triangles) impl_->triangles.emplace_back(point(t[0]), point(t[1]), point(t[2]));
  impl_->tree.insert(impl_->triangles.begin(), impl_->triangles.end());
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
}

CgalClosestPoint::~CgalClosestPoint() = default;

double CgalClosestPoint::distance(const Vec3& p) const {
  return std::sqrt(impl_->tree.squared_distance(Kernel::Point_3(p.x(), p.y(), p.z())));
}

}  // namespace overcoat::bench
