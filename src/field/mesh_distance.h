#pragma once
// Exact distance to a triangle mesh through Embree's BVH point query, signed by the closest
// feature's angle-weighted pseudonormal (paper 3.3.4, DESIGN.md §2) on closed oriented
// meshes, and by the generalized winding number on any other (field/sign_method.h).
// Overlapping closed parts give their union's signed distance.

#include <array>
#include <cstdint>
#include <utility>
#include <limits>
#include <memory>
#include <vector>

#include "field/fast_winding_number.h"
#include "field/pseudonormals.h"
#include "field/sign_method.h"
#include "geometry/triangle_closest_point.h"
#include "mesh/triangle_mesh.h"

namespace overcoat {

struct MeshDistanceResult {
  double signedDistance = 0.0;  // world units, negative inside
  Vec3 closestPoint = Vec3::Zero();
  Vec3 gradient = Vec3::Zero();  // unit; sign * (x - c)/|x - c|, or the pseudonormal on the surface
  std::uint32_t triangle = 0;    // index into the mesh given to the constructor
  TriangleFeature feature = TriangleFeature::Face;
};

// Owns the Embree scene, the pseudonormals and a coarse grid of distance upper bounds.
// Queries are thread-safe and allocate nothing.
class MeshDistance {
 public:
  // Builds the BVH over the mesh's non-degenerate triangles. Throws ArgumentError if the
  // mesh has no non-degenerate triangle.
  explicit MeshDistance(TriangleMesh mesh);
  ~MeshDistance();
  MeshDistance(const MeshDistance&) = delete;
  MeshDistance& operator=(const MeshDistance&) = delete;

  // Signed distance and gradient at pWorld. The search radius starts at the distance to the
  // closest triangles of the coarse grid nodes around pWorld and, if given, to
  // `guessTriangle` (e.g. the previous query's closest triangle); the answer is exact.
  MeshDistanceResult query(const Vec3& pWorld, std::uint32_t guessTriangle = kNoTriangle) const;
  static constexpr std::uint32_t kNoTriangle = 0xffffffffu;

  // Same result without any seed radius (Embree's search starts unbounded): the baseline
  // the coarse grid is measured against.
  MeshDistanceResult queryUnseeded(const Vec3& pWorld) const;

  // Same result, by testing every triangle: the reference for tests and benchmarks.
  MeshDistanceResult queryBruteForce(const Vec3& pWorld) const;

  // An upper bound on the unsigned distance at pWorld (world units): the distance to the
  // closest triangles of the coarse grid's nodes around it.
  double coarseUpperBound(const Vec3& pWorld) const;

  const TriangleMesh& mesh() const { return mesh_; }
  const SignChoice& sign() const { return sign_; }
  // A bound on the signed distance's slope (world units per world unit): 1 for a distance
  // signed by pseudonormals; more where the winding number's sign blends across a hole.
  double slopeBound() const { return winding_ ? kWindingSlopeBound : 1.0; }
  // Measured up to 1.32 on lines through a hole's rim (tests/field/fast_winding_number_test).
  static constexpr double kWindingSlopeBound = 1.5;
  const Pseudonormals& pseudonormals() const { return normals_; }
  Aabb bounds() const { return bounds_; }

 private:
  struct Embree;
  friend struct MeshDistanceQuery;

  // Embree point query with the search radius seeded at `seed` (any upper bound, or inf).
  MeshDistanceResult search(const Vec3& p, double seed) const;
  MeshDistanceResult finish(const Vec3& p, std::uint32_t tri, const TriangleClosestPoint& cp) const;
  void buildBoundGrid();

  TriangleMesh mesh_;
  std::vector<std::uint32_t> live_;  // non-degenerate triangles; Embree primID indexes this
  Pseudonormals normals_;
  SignChoice sign_;
  std::unique_ptr<FastWindingNumber> winding_;  // when sign_ is by the winding number

  // Closed parts whose boxes overlap another's, each with a distance of its own: the field is
  // their union's, the least of their signed distances, so no face buried in another part
  // is a surface. Empty for a single part, for parts apart, and with cavities.
  struct Part {
    std::unique_ptr<MeshDistance> distance;
    std::vector<std::uint32_t> meshTriangle;  // this mesh's index of each of its triangles
    Aabb box;
  };
  std::vector<Part> parts_;
  std::vector<std::uint32_t> partOfTriangle_;  // index into parts_, or kNoPart
  static constexpr std::uint32_t kNoPart = 0xffffffffu;
  void buildParts();
  MeshDistanceResult unite(const Vec3& p, MeshDistanceResult nearest, bool bruteForce) const;
  Aabb bounds_;
  double lengthScale_ = 1.0;  // bbox diagonal, world units
  std::unique_ptr<Embree> embree_;

  // Unsigned distance from p to triangle `tri`, world units.
  double triangleDistance(const Vec3& p, std::uint32_t tri) const;
  void buildBoundingSpheres();

  struct BoundingSphere {
    Vec3 centre;
    double radius;
  };
  std::vector<BoundingSphere> spheres_;  // per triangle: cheap rejection

  // Coarse grid holding the closest triangle of each node.
  Aabb gridBox_;
  Eigen::Vector3i gridNodes_ = Eigen::Vector3i::Zero();
  Vec3 gridSpacing_ = Vec3::Ones();
  std::vector<std::uint32_t> gridTriangle_;
};

}  // namespace overcoat
