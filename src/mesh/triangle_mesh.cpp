#include "mesh/triangle_mesh.h"

#include <Eigen/Geometry>
#include <utility>

namespace overcoat {

double signedVolume(const TriangleMesh& mesh) {
  double sixV = 0.0;
  for (const auto& t : mesh.triangles)
    sixV += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return sixV / 6.0;
}

void flipOrientation(TriangleMesh& mesh) {
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

void transformMesh(TriangleMesh& mesh, const Mat4& worldFromMesh) {
  const Eigen::Matrix3d linear = worldFromMesh.topLeftCorner<3, 3>();
  const Vec3 translation = worldFromMesh.topRightCorner<3, 1>();
  for (Vec3& v : mesh.vertices) v = linear * v + translation;
  if (linear.determinant() < 0.0) flipOrientation(mesh);
}

}  // namespace overcoat
