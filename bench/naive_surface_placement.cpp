#include "naive_surface_placement.h"

#include <cmath>
#include <limits>

namespace overcoat::bench {

std::optional<RayHit> firstHit(const TriangleMesh& mesh, const Ray& ray) {
  double best = std::numeric_limits<double>::infinity();
  std::optional<RayHit> hit;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3 e1 = mesh.vertices[t[1]] - a, e2 = mesh.vertices[t[2]] - a;
    const Vec3 p = ray.direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;
    const double inv = 1.0 / det;
    const Vec3 s = ray.origin - a;
    const double u = s.dot(p) * inv;
    if (u < 0.0 || u > 1.0) continue;
    const Vec3 q = s.cross(e1);
    const double v = ray.direction.dot(q) * inv;
    if (v < 0.0 || u + v > 1.0) continue;
    const double tRay = e2.dot(q) * inv;
    if (tRay <= 0.0 || tRay >= best) continue;
    best = tRay;
    hit = RayHit{ray.at(tRay), e1.cross(e2).normalized()};
  }
  return hit;
}

std::vector<std::optional<Vec3>> placeOnSurface(const TriangleMesh& mesh, const Camera& camera,
                                                const std::vector<Vec2>& sPixels, double offsetWorld) {
  std::vector<std::optional<Vec3>> out;
  out.reserve(sPixels.size());
  for (const Vec2& s : sPixels) {
    const std::optional<RayHit> hit = firstHit(mesh, camera.rayThrough(s));
    out.push_back(hit ? std::optional<Vec3>(hit->pointWorld + offsetWorld * hit->normal) : std::nullopt);
  }
  return out;
}

}  // namespace overcoat::bench
