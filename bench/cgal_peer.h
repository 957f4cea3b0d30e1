#pragma once
// The benchmark peer for exact queries: CGAL's AABB tree closest point (unsigned), on the
// same mesh and points. Bench-only; CGAL stays out of the library.

#include <memory>

#include "mesh/triangle_mesh.h"

namespace overcoat::bench {

class CgalClosestPoint {
 public:
  explicit CgalClosestPoint(const TriangleMesh& mesh);  // builds the tree and its KD-tree hint
  ~CgalClosestPoint();
  CgalClosestPoint(const CgalClosestPoint&) = delete;
  CgalClosestPoint& operator=(const CgalClosestPoint&) = delete;

  // Unsigned distance from p to the mesh, world units.
  double distance(const Vec3& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace overcoat::bench
