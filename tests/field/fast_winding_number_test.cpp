// The hierarchical winding number against every triangle's solid angle (tests/field/
// winding_number.h, which shares no code with it), its gradient against finite differences
// of that reference, and the proxy distance it signs on open meshes.

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <random>

#include "field/fast_winding_number.h"
#include "field/mesh_distance.h"
#include "test_meshes.h"
#include "winding_number.h"

using namespace overcoat;

namespace {

// Points uniform in the mesh's bbox scaled by 1.6, and points within 2% of the diagonal of a
// vertex (near the surface, where the tree opens most).
std::vector<Vec3> probePoints(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Aabb box = mesh.bounds().scaled(1.6);
  const double diag = mesh.bounds().diagonal();
  std::vector<Vec3> out;
  for (std::size_t n = 0; n < count; ++n) {
    if (n % 2 == 0) {
      out.push_back(box.center() + 0.5 * box.extent().cwiseProduct(Vec3(u(rng), u(rng), u(rng))));
    } else {
      const Vec3& v = mesh.vertices[std::size_t(std::abs(u(rng)) * double(mesh.vertices.size())) % mesh.vertices.size()];
      out.push_back(v + 0.02 * diag * Vec3(u(rng), u(rng), u(rng)));
    }
  }
  return out;
}

}  // namespace

TEST_CASE("the hierarchical winding number agrees with every triangle's solid angle", "[field][winding]") {
  for (const std::string name : {"sphere.obj", "torus.obj", "star.obj", "sphere_open.obj", "two_spheres.obj"}) {
    const TriangleMesh mesh = test::loadTestMesh(name);
    const FastWindingNumber tree(mesh);
    double worst = 0.0;
    for (const Vec3& p : probePoints(mesh, 2000, 11)) {
      const double reference = test::windingNumber(mesh, p);
      const double err = std::abs(tree.evaluate(p).value - reference);
      worst = std::max(worst, err);
    }
    INFO(name << ": " << mesh.triangles.size() << " triangles, " << tree.nodeCount() << " nodes, largest error " << worst);
    // Measured 0.0035-0.0054; below the proxy distance's snap (0.02), so parts where the
    // winding number is clearly 0 or 1 keep their exact distance.
    CHECK(worst < 0.01);
  }
}

TEST_CASE("the winding number's gradient is the derivative of its value", "[field][winding]") {
  const TriangleMesh mesh = test::loadTestMesh("sphere_open.obj");
  const FastWindingNumber tree(mesh);
  const double diag = mesh.bounds().diagonal();
  const double step = 1e-5 * diag;
  int checked = 0;
  double worst = 0.0;
  for (const Vec3& p : probePoints(mesh, 400, 12)) {
    const Vec3 g = tree.evaluate(p).gradient;
    Vec3 fd;
    for (int k = 0; k < 3; ++k) {
      Vec3 e = Vec3::Zero();
      e[k] = step;
      fd[k] = (test::windingNumber(mesh, p + e) - test::windingNumber(mesh, p - e)) / (2.0 * step);
    }
    INFO("at " << p.transpose() << ": gradient " << g.transpose() << ", finite differences " << fd.transpose());
    // The expansion's own gradient: off by the far field's error over the clusters'
    // distance (measured: at most 0.036 per unit length, beside the surface).
    worst = std::max(worst, (g - fd).norm() / (0.1 * fd.norm() + 1.0));
    CHECK((g - fd).norm() <= 0.1 * fd.norm() + 0.05);
    ++checked;
  }
  INFO("largest error " << worst);
  CHECK(checked == 400);
}

TEST_CASE("an open mesh is signed by its winding number, continuously across its hole", "[field][winding]") {
  const TriangleMesh open = test::loadTestMesh("sphere_open.obj");
  const MeshDistance distance(open);
  REQUIRE(distance.sign().method == SignMethod::WindingNumber);
  CHECK(distance.sign().reason.find("open") != std::string::npos);
  CHECK(MeshDistance(test::loadTestMesh("sphere.obj")).sign().method == SignMethod::Pseudonormal);

  // Where the winding number is clear, the exact distance with its sign; unsigned distance
  // by brute force over the triangles.
  const auto unsignedDistance = [&](const Vec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < open.triangles.size(); ++t)
      best = std::min(best, (p - closestPointOnTriangle(p, open.corner(t, 0), open.corner(t, 1), open.corner(t, 2)).point).norm());
    return best;
  };
  int clear = 0;
  for (const Vec3& p : probePoints(open, 1000, 13)) {
    const double w = test::windingNumber(open, p);
    const MeshDistanceResult r = distance.query(p);
    if (w > 0.015 && w < 0.985) continue;  // the snap (0.02) less the tree's error
    ++clear;
    CHECK(r.signedDistance == Approx((w > 0.5 ? -1.0 : 1.0) * unsignedDistance(p)).margin(1e-12));
  }
  CHECK(clear > 800);

  // Along lines through the hole the field is continuous and changes sign once, where the
  // winding number crosses 1/2: its slope between samples stays near the distance's own.
  const auto [rim, rimEdges] = test::boundaryEdgeCentre(open);
  REQUIRE(rimEdges > 0);
  const Vec3 axis = rim.normalized();
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double steepest = 0.0;
  for (int line = 0; line < 20; ++line) {
    const Vec3 centre = rim + 0.1 * Vec3(u(rng), u(rng), u(rng)).cross(axis);
    const Vec3 a = centre + 0.3 * axis, b = centre - 0.3 * axis;
    const int n = 600;
    int signChanges = 0;
    double previous = distance.query(a).signedDistance;
    for (int k = 1; k <= n; ++k) {
      const Vec3 p = a + (b - a) * (double(k) / n);
      const double f = distance.query(p).signedDistance;
      steepest = std::max(steepest, std::abs(f - previous) / ((b - a).norm() / n));
      signChanges += (f < 0.0) != (previous < 0.0) ? 1 : 0;
      previous = f;
    }
    INFO("line " << line);
    CHECK(signChanges == 1);
  }
  // Measured 1.32 near the rim: the slope bound the field declares for such meshes (1.5)
  // must hold.
  INFO("steepest slope " << steepest);
  CHECK(steepest <= distance.slopeBound());
  CHECK(MeshDistance(test::loadTestMesh("sphere.obj")).slopeBound() == 1.0);
}
