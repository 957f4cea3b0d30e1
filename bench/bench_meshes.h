#pragma once
// Procedural proxy meshes and point sets for the benchmarks, with fixed seeds.

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "field/sculpt_stroke.h"
#include "mesh/triangle_mesh.h"
#include "util/error.h"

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

// The unit icosphere: an icosahedron with each triangle split in four `subdivisions` times
// (20 * 4^subdivisions triangles), closed and outward.
inline TriangleMesh unitIcosphere(int subdivisions) {
  TriangleMesh mesh;
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  for (const Vec3& v : {Vec3(-1, g, 0), Vec3(1, g, 0), Vec3(-1, -g, 0), Vec3(1, -g, 0), Vec3(0, -1, g), Vec3(0, 1, g),
                        Vec3(0, -1, -g), Vec3(0, 1, -g), Vec3(g, 0, -1), Vec3(g, 0, 1), Vec3(-g, 0, -1), Vec3(-g, 0, 1)})
    mesh.vertices.push_back(v.normalized());
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      mesh.vertices.push_back((mesh.vertices[a] + mesh.vertices[b]).normalized());
      const auto id = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
      midpoints.emplace(key, id);
      return id;
    };
    std::vector<std::array<std::uint32_t, 3>> finer;
    for (const auto& t : mesh.triangles) {
      const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      finer.push_back({t[0], ab, ca});
      finer.push_back({t[1], bc, ab});
      finer.push_back({t[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    mesh.triangles = std::move(finer);
  }
  return mesh;
}

// Writes `mesh` as a Wavefront OBJ (full double precision). Throws IoError naming `what`.
inline void writeObjFile(const TriangleMesh& mesh, const std::string& path, const std::string& what) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw IoError(path, "", "cannot create " + what);
  char line[128];
  for (const Vec3& v : mesh.vertices) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
    out << line;
  }
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  if (!out.flush()) throw IoError(path, "", "cannot write " + what);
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
