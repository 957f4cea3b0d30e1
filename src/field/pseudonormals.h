#pragma once
// Angle-weighted pseudonormals of a triangle mesh's faces, edges and vertices
// (Baerentzen & Aanaes 2005): the sign of the signed distance at any closest feature.

#include <vector>

#include "mesh/triangle_mesh.h"

namespace overcoat {

struct Pseudonormals {
  std::vector<Vec3> face;    // per triangle, unit
  std::vector<Vec3> edge;    // per triangle corner edge 3*t+k (edge k joins corner k, k+1), unit
  std::vector<Vec3> vertex;  // per vertex, unit (zero for unused vertices)
};

// Computes all pseudonormals. Degenerate triangles (zero area) contribute nothing; their
// own normals are zero. An edge of an open mesh has its one face's normal.
Pseudonormals computePseudonormals(const TriangleMesh& mesh);

}  // namespace overcoat
