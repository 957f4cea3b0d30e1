#pragma once
// The shared test meshes: the files in data/meshes (written by scripts/make_meshes.py).

#include <string>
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

inline TriangleMesh loadTestMesh(const std::string& name) {
  TriangleMesh mesh = importMesh(dataPath("meshes/" + name));
  prepareProxyMesh(mesh);
  return mesh;
}

}  // namespace overcoat::test
