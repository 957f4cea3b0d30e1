#pragma once
// An indexed triangle mesh: the proxy geometry that shapes a canvas (DESIGN.md §1).

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/aabb.h"
#include "geometry/vec3.h"

namespace overcoat {

struct TriangleMesh {
  std::vector<Vec3> vertices;                          // world units
  std::vector<std::array<std::uint32_t, 3>> triangles; // counter-clockwise seen from outside

  Aabb bounds() const {
    Aabb b;
    for (const Vec3& v : vertices) b.extend(v);
    return b;
  }
  Vec3 corner(std::size_t tri, int k) const { return vertices[triangles[tri][k]]; }
};

// Signed volume enclosed by the mesh (divergence theorem); positive when a closed mesh is
// oriented outward. Meaningless for open meshes.
double signedVolume(const TriangleMesh& mesh);

// Reverses the winding of every triangle (inward <-> outward).
void flipOrientation(TriangleMesh& mesh);

// Applies an affine transform (column-major 4x4, world from mesh) to every vertex.
// A transform with negative determinant also flips the winding so outward stays outward.
void transformMesh(TriangleMesh& mesh, const Mat4& worldFromMesh);

}  // namespace overcoat
