#include <catch2/catch.hpp>
#include <random>

#include "field/mesh_distance.h"
#include "test_meshes.h"
#include "winding_number.h"

using namespace overcoat;

namespace {

// Random points: half uniform in 1.5x the bounding box, half within 2% of the diagonal of
// the surface (near random vertices, edge midpoints and face centres).
std::vector<Vec3> testPoints(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Aabb box = mesh.bounds().scaled(1.5);
  const double diag = mesh.bounds().diagonal();
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < count; ++i) {
    if (i % 2 == 0) {
      points.push_back(box.lo + Vec3(u01(rng), u01(rng), u01(rng)).cwiseProduct(box.extent()));
      continue;
    }
    const auto& t = mesh.triangles[rng() % mesh.triangles.size()];
    const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    Vec3 anchor;
    switch (rng() % 3) {
      case 0: anchor = a; break;                   // vertex
      case 1: anchor = 0.5 * (a + b); break;       // edge
      default: anchor = (a + b + c) / 3.0; break;  // face
    }
    const double r = 0.02 * diag * std::pow(10.0, -3.0 * u01(rng));  // 2% down to 0.002%
    points.push_back(anchor + r * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized());
  }
  return points;
}

}  // namespace

TEST_CASE("Embree-backed distance equals brute force over all triangles", "[field]") {
  for (const std::string& name : test::closedTestMeshes()) {
    INFO(name);
    const MeshDistance distance(test::loadTestMesh(name));
    const double diag = distance.bounds().diagonal();
    for (const Vec3& p : testPoints(distance.mesh(), 4000, 11)) {
      const MeshDistanceResult fast = distance.query(p);
      const MeshDistanceResult slow = distance.queryBruteForce(p);
      const double tol = 1e-9 * std::max(std::abs(slow.signedDistance), 1e-6 * diag);
      REQUIRE(std::abs(std::abs(fast.signedDistance) - std::abs(slow.signedDistance)) <= tol);
    }
  }
}

TEST_CASE("far from a tiny mesh the distance is still brute force's", "[field]") {
  // Fuzz finding 8 (docs/hardening.md): a mesh 1e-19 across queried 0.4 away put the
  // coarse grid's cell index past int's range: undefined behaviour, which clang's UBSan
  // reports (the CI fuzz stage replays the input); GCC's -fsanitize=undefined leaves
  // float-cast-overflow out, so here the answers are checked.
  for (const double size : {1e-19, 1e-9, 1.0}) {
    INFO(size);
    TriangleMesh tiny = test::loadTestMesh("box.obj");
    for (Vec3& v : tiny.vertices) v *= size;
    const MeshDistance distance(tiny);
    // Magnitudes: 1e31 times the mesh's size away, which face is closest (and so the sign)
    // is decided by rounding.
    for (const Vec3& p : {Vec3(0.1, 0.2, 0.3), Vec3(-1e6, 3.0, 1e12), Vec3(1e300, 0.0, 0.0)}) {
      INFO(p.transpose());
      const double fast = distance.query(p).signedDistance, slow = distance.queryBruteForce(p).signedDistance;
      REQUIRE(std::abs(fast) == Approx(std::abs(slow)).epsilon(1e-12));
    }
    if (size < 1e-3) REQUIRE(distance.query(Vec3(0.1, 0.2, 0.3)).signedDistance > 0.0);  // outside the tiny box
  }
}

TEST_CASE("any guessed triangle and the unseeded search give the same answer", "[field]") {
  const MeshDistance distance(test::loadTestMesh("torus.obj"));
  std::mt19937_64 rng(3);
  for (const Vec3& p : testPoints(distance.mesh(), 2000, 5)) {
    const double exact = distance.queryBruteForce(p).signedDistance;
    const auto guess = static_cast<std::uint32_t>(rng() % distance.mesh().triangles.size());
    REQUIRE(distance.query(p, guess).signedDistance == Approx(exact).margin(1e-12));
    REQUIRE(distance.queryUnseeded(p).signedDistance == Approx(exact).margin(1e-12));
    REQUIRE(distance.coarseUpperBound(p) >= std::abs(exact) * (1.0 - 1e-12));
  }
}

TEST_CASE("signs agree with the winding number for 10,000 points, also near edges and vertices", "[field]") {
  std::size_t checked = 0;
  for (const std::string& name : test::closedTestMeshes()) {
    INFO(name);
    const MeshDistance distance(test::loadTestMesh(name));
    for (const Vec3& p : testPoints(distance.mesh(), 2500, 17)) {
      const double w = test::windingNumber(distance.mesh(), p);
      const bool inside = w > 0.5;
      const double d = distance.query(p).signedDistance;
      INFO("p = " << p.transpose() << " d = " << d << " w = " << w);
      REQUIRE((d < 0.0) == inside);
      ++checked;
    }
  }
  CHECK(checked == 10000);
}

TEST_CASE("the gradient matches central differences away from the medial axis", "[field]") {
  for (const std::string& name : test::closedTestMeshes()) {
    INFO(name);
    const MeshDistance distance(test::loadTestMesh(name));
    const double h = 1e-6 * distance.bounds().diagonal();
    std::size_t compared = 0, total = 0;
    for (const Vec3& p : testPoints(distance.mesh(), 1000, 23)) {
      const MeshDistanceResult r = distance.query(p);
      if (std::abs(r.signedDistance) < 1e3 * h) continue;  // too close for differences
      ++total;
      // Skip points near the medial axis: there the closest point jumps.
      Vec3 fd;
      bool smooth = true;
      for (int k = 0; k < 3; ++k) {
        const MeshDistanceResult plus = distance.query(p + h * Vec3::Unit(k));
        const MeshDistanceResult minus = distance.query(p - h * Vec3::Unit(k));
        smooth = smooth && (plus.closestPoint - r.closestPoint).norm() < 10 * h &&
                 (minus.closestPoint - r.closestPoint).norm() < 10 * h;
        fd[k] = (plus.signedDistance - minus.signedDistance) / (2 * h);
      }
      if (!smooth) continue;
      ++compared;
      REQUIRE((fd - r.gradient).norm() < 1e-4);
      REQUIRE(r.gradient.norm() == Approx(1.0).epsilon(1e-12));
    }
    CHECK(compared > total / 2);
  }
}

TEST_CASE("on the surface the gradient is the feature's pseudonormal", "[field]") {
  const MeshDistance distance(test::loadTestMesh("box.obj"));
  const MeshDistanceResult corner = distance.query({1, 1, 1});
  CHECK(corner.signedDistance == Approx(0.0).margin(1e-15));
  CHECK((corner.gradient - Vec3(1, 1, 1).normalized()).norm() < 1e-12);
  const MeshDistanceResult edge = distance.query({1, 1, 0.3});
  CHECK((edge.gradient - Vec3(1, 1, 0).normalized()).norm() < 1e-12);
  const MeshDistanceResult face = distance.query({1, 0.2, 0.3});
  CHECK((face.gradient - Vec3(1, 0, 0)).norm() < 1e-12);
}

TEST_CASE("an open mesh still gives a distance, and a mesh without surface is refused", "[field]") {
  const MeshDistance open(test::loadTestMesh("sphere_open.obj"));
  CHECK(std::abs(open.query({0, 0, 3}).signedDistance) == Approx(2.0).epsilon(1e-2));
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  CHECK_THROWS(MeshDistance(flat));
}
