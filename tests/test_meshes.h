#pragma once
// The shared test meshes: the files in data/meshes (written by scripts/make_meshes.py).

#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mesh/mesh_import.h"
#include "mesh/mesh_validation.h"

namespace overcoat::test {

inline std::string dataPath(const std::string& relative) { return std::string(OVERCOAT_DATA_DIR) + "/" + relative; }

// Closed test solids: sphere, box, torus and the concave star prism.
inline const std::vector<std::string>& closedTestMeshes() {
  static const std::vector<std::string> names = {"sphere.obj", "box.obj", "torus.obj", "star.obj"};
  return names;
}

// The mean of the midpoints of the edges only one triangle uses (a hole's rim), and how many
// there are (0: the mesh is closed and the centre is zero).
inline std::pair<Vec3, int> boundaryEdgeCentre(const TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++uses[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  Vec3 sum = Vec3::Zero();
  int edges = 0;
  for (const auto& [edge, count] : uses)
    if (count == 1) sum += 0.5 * (mesh.vertices[edge.first] + mesh.vertices[edge.second]), ++edges;
  return {edges > 0 ? Vec3(sum / edges) : Vec3::Zero(), edges};
}

inline TriangleMesh loadTestMesh(const std::string& name) {
  TriangleMesh mesh = importMesh(dataPath("meshes/" + name));
  prepareProxyMesh(mesh);
  return mesh;
}

}  // namespace overcoat::test
