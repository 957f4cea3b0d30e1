#pragma once
// Procedural proxy meshes and point sets for the benchmarks, with fixed seeds.

#include <cmath>
#include <random>
#include <vector>

#include "field/sculpt_stroke.h"
#include "mesh/triangle_mesh.h"

namespace overcoat::bench {

// A closed, outward torus (major radius 1, minor 0.35) with bumps on its tube, nu x nv x 2
// triangles: bumpyTorus(320, 160) has 102,400.
inline TriangleMesh bumpyTorus(int nu, int nv) {
  TriangleMesh mesh;
  for (int i = 0; i < nu; ++i) {
    const double u = 2 * M_PI * i / nu;
    for (int j = 0; j < nv; ++j) {
      const double w = 2 * M_PI * j / nv;
      const double minor = 0.35 * (1.0 + 0.15 * std::sin(7 * u) * std::sin(5 * w));
      const double r = 1.0 + minor * std::cos(w);
      mesh.vertices.emplace_back(r * std::cos(u), r * std::sin(u), minor * std::sin(w));
    }
  }
  const auto id = [nv](int i, int j) { return static_cast<std::uint32_t>(i * nv + j); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int i1 = (i + 1) % nu, j1 = (j + 1) % nv;
      mesh.triangles.push_back({id(i, j), id(i1, j), id(i1, j1)});
      mesh.triangles.push_back({id(i, j), id(i1, j1), id(i, j1)});
    }
  return mesh;
}

// Uniform points in `box` (world units).
inline std::vector<Vec3> uniformPoints(const Aabb& box, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> points(count);
  for (Vec3& p : points) p = box.lo + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(box.extent());
  return points;
}

// Points within `band` (world units) of random surface points of the mesh.
inline std::vector<Vec3> nearSurfacePoints(const TriangleMesh& mesh, double band, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Vec3> points(count);
  for (Vec3& p : points) {
    const auto& t = mesh.triangles[rng() % mesh.triangles.size()];
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Vec3 s = mesh.vertices[t[0]] + a * (mesh.vertices[t[1]] - mesh.vertices[t[0]]) +
                   b * (mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    p = s + band * u(rng) * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
  }
  return points;
}

// `count` short sculpt polylines on the mesh surface, radius `radius` (world units), amplitudes
// of both signs up to 0.3 radius: a heavily sculpted proxy.
inline std::vector<SculptStroke> surfaceSculpts(const TriangleMesh& mesh, std::size_t count, double radius,
                                                std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const std::vector<Vec3> anchors = nearSurfacePoints(mesh, 0.0, count, seed + 1);
  std::vector<SculptStroke> strokes(count);
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3 dir = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    for (int k = 0; k < 4; ++k) strokes[i].pointsWorld.push_back(anchors[i] + 0.5 * radius * k * dir);
    strokes[i].radius = radius;
    strokes[i].amplitude = 0.3 * radius * (2 * u(rng) - 1);
  }
  return strokes;
}

}  // namespace overcoat::bench
