#pragma once
// Validation report of a proxy mesh: is it a closed, manifold, consistently and outward
// oriented solid, as the signed distance field needs (paper 3.1)?

#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace overcoat {

struct MeshReport {
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  Aabb bbox;                          // world units
  bool closed = false;                // every edge shared by exactly two triangles
  bool manifold = false;              // no edge shared by more than two triangles
  bool oriented = false;              // every two-triangle edge used once in each direction
  bool outward = false;               // positive signed volume (closed meshes only)
  double signedVolume = 0.0;          // world units cubed
  std::size_t boundaryEdges = 0;      // edges with one triangle
  std::size_t nonManifoldEdges = 0;   // edges with three or more triangles
  std::size_t misorientedEdges = 0;   // two-triangle edges used twice in the same direction
  std::size_t degenerate = 0;         // zero-area triangles or repeated corners
  std::size_t components = 0;         // connected by shared vertices
  bool flipped = false;               // set by prepareProxyMesh when it reversed the winding
  std::vector<std::string> warnings;  // for the person: what is wrong and what it means
};

// Measures the mesh; changes nothing.
MeshReport validateMesh(const TriangleMesh& mesh);

// Validates, and flips the components of a closed, consistently oriented mesh that face into
// the solid: each component inside an even number of others (a separate body) is made to
// enclose positive volume, one inside an odd number (a cavity's wall) negative. A component
// is inside another when its sampled vertices all are; one that only overlaps another (a
// nose on a head) is a separate body. The report
// says whether it flipped and warns about open or non-manifold meshes (their sign may be
// wrong near holes).
MeshReport prepareProxyMesh(TriangleMesh& mesh);

// Connected component (by shared vertices) of each triangle, numbered 0 .. count - 1.
std::vector<std::uint32_t> triangleComponents(const TriangleMesh& mesh, std::uint32_t& count);

// What each component of `component` (triangleComponents) encloses and spans.
struct ComponentExtent {
  double signedVolume = 0.0;  // world units cubed; positive when it faces outward
  Aabb box;                   // world units
  std::size_t triangles = 0;
};
std::vector<ComponentExtent> componentExtents(const TriangleMesh& mesh, const std::vector<std::uint32_t>& component,
                                              std::uint32_t count);

// True when triangle t has zero area (relative to `lengthScale`, world units) or a
// repeated corner.
bool isDegenerateTriangle(const TriangleMesh& mesh, std::size_t t, double lengthScale);

}  // namespace overcoat
