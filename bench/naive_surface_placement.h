#pragma once
// The naive stroke placement other painting tools use, as the quality peer: cast each
// point's view ray at the mesh, and place the point at the first hit plus a fixed offset
// along the hit triangle's normal (Blender Grease Pencil's "surface" placement). A point
// whose ray misses the mesh is not placed.

#include <optional>
#include <vector>

#include "geometry/camera.h"
#include "mesh/triangle_mesh.h"

namespace overcoat::bench {

// First hit of the ray with the mesh (brute force over every triangle, Moeller-Trumbore):
// the hit point and the hit triangle's unit geometric normal (world units), or nullopt.
struct RayHit {
  Vec3 pointWorld;
  Vec3 normal;
};
std::optional<RayHit> firstHit(const TriangleMesh& mesh, const Ray& ray);

// Per input point: hit + offsetWorld * normal, or nullopt where the ray misses.
std::vector<std::optional<Vec3>> placeOnSurface(const TriangleMesh& mesh, const Camera& camera,
                                                const std::vector<Vec2>& sPixels, double offsetWorld);

}  // namespace overcoat::bench
