#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>
#include <utility>

#include "field/mesh_distance.h"
#include "mesh/mesh_import.h"
#include "mesh/mesh_validation.h"
#include "sanitized_build.h"
#include "test_meshes.h"
#include "util/error.h"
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

// Closest point of triangle (a, b, c) to p, written apart from geometry/ (which uses
// Ericson's Voronoi regions): the projection onto the plane if it falls inside, else the
// closest of the three edges, each a clamped segment projection.
Vec3 referenceClosestPoint(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a).normalized();
  const Vec3 q = p - n.dot(p - a) * n;
  // Inside iff q is on the inner side of all three edges.
  if (n.dot((b - a).cross(q - a)) >= 0.0 && n.dot((c - b).cross(q - b)) >= 0.0 && n.dot((a - c).cross(q - c)) >= 0.0)
    return q;
  Vec3 best = a;
  for (const auto& [s, e] : {std::pair<Vec3, Vec3>{a, b}, {b, c}, {c, a}}) {
    const double t = std::clamp((p - s).dot(e - s) / (e - s).squaredNorm(), 0.0, 1.0);
    const Vec3 x = s + t * (e - s);
    if ((p - x).squaredNorm() < (p - best).squaredNorm()) best = x;
  }
  return best;
}

struct ReferenceDistance {
  double signedDistance = 0.0;  // sign from the winding number: negative inside
  Vec3 closestPoint;
  double spread = 0.0;  // how far apart the closest points of all near-closest triangles lie
};

// Every non-degenerate triangle's closest point; the nearest wins, and the winding number
// (not the pseudonormals) decides the sign. `tol` is what counts as a tie.
ReferenceDistance referenceDistance(const TriangleMesh& mesh, const Vec3& p, double tol) {
  std::vector<std::pair<double, Vec3>> perTriangle;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    if ((b - a).cross(c - a).norm() == 0.0) continue;
    const Vec3 x = referenceClosestPoint(p, a, b, c);
    perTriangle.emplace_back((p - x).norm(), x);
  }
  ReferenceDistance r;
  const auto best = std::min_element(perTriangle.begin(), perTriangle.end(),
                                     [](const auto& l, const auto& m) { return l.first < m.first; });
  r.closestPoint = best->second;
  for (const auto& [d, x] : perTriangle)
    if (d <= best->first + tol) r.spread = std::max(r.spread, (x - r.closestPoint).norm());
  r.signedDistance = test::windingNumber(mesh, p) > 0.5 ? -best->first : best->first;
  return r;
}

}  // namespace

TEST_CASE("Embree-backed distance equals an independent brute force: distance, closest point, sign", "[field]") {
  for (const std::string& name : test::closedTestMeshes()) {
    INFO(name);
    const MeshDistance distance(test::loadTestMesh(name));
    const TriangleMesh& mesh = distance.mesh();
    const double diag = distance.bounds().diagonal();
    double worstDistance = 0.0, worstPoint = 0.0, worstOnTriangle = 0.0;
    std::size_t ties = 0;
    for (const Vec3& p : testPoints(mesh, test::sanitizedCount(4000), 11)) {
      INFO("p = " << p.transpose());
      const ReferenceDistance ref = referenceDistance(mesh, p, 1e-9 * diag);
      // Rounding only: measured at worst 0.054 of 1e-9 |d| (torus), so 1e-10 |d|.
      const double tol = 1e-10 * std::max(std::abs(ref.signedDistance), 1e-6 * diag);
      for (const MeshDistanceResult& r : {distance.query(p), distance.queryBruteForce(p)}) {
        // The signed distance: magnitude and sign.
        worstDistance = std::max(worstDistance, std::abs(r.signedDistance - ref.signedDistance) / tol);
        REQUIRE(std::abs(r.signedDistance - ref.signedDistance) <= tol);
        // The closest point: on the triangle the result names, at the reported distance,
        // and the reference's own closest point unless near-closest triangles disagree
        // (a point near the medial axis).
        const auto& t = mesh.triangles[r.triangle];
        const Vec3 onTriangle =
            referenceClosestPoint(r.closestPoint, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
        worstOnTriangle = std::max(worstOnTriangle, (onTriangle - r.closestPoint).norm() / diag);
        REQUIRE((onTriangle - r.closestPoint).norm() <= 1e-15 * diag);  // measured: 8.5e-17 diag
        REQUIRE(std::abs((p - r.closestPoint).norm() - std::abs(ref.signedDistance)) <= tol);
        if (ref.spread > 1e-9 * diag) {
          ++ties;
          continue;
        }
        worstPoint = std::max(worstPoint, (r.closestPoint - ref.closestPoint).norm() / diag);
        REQUIRE((r.closestPoint - ref.closestPoint).norm() <= 1e-15 * diag);  // measured: 1.6e-16 diag
      }
    }
    INFO("worst |d - ref| " << worstDistance << " of tol, closest point " << worstPoint << " diag, off its triangle "
                            << worstOnTriangle << " diag, medial ties " << ties);
    CHECK(ties < 20);  // measured: 6 to 8 of the 8,000 results per mesh (release)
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
  CHECK_THROWS_AS(MeshDistance(flat), ArgumentError);
  CHECK_THROWS_WITH(MeshDistance(flat), Catch::Contains("no non-degenerate triangle"));
}

TEST_CASE("mixed-orientation components in one file: each solid's inside is inside, a cavity stays a cavity",
          "[field][mesh]") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("overcoat-mixed-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // Writes the components as one OBJ, each winding reversed where `inward` says so.
  const auto writeObj = [&](const std::string& name, const std::vector<TriangleMesh>& parts,
                            const std::vector<bool>& inward) {
    std::ofstream out(dir / name);
    std::size_t base = 1;
    for (std::size_t c = 0; c < parts.size(); ++c) {
      for (const Vec3& v : parts[c].vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
      for (const auto& t : parts[c].triangles)
        out << "f " << base + t[0] << " " << base + (inward[c] ? t[2] : t[1]) << " " << base + (inward[c] ? t[1] : t[2])
            << "\n";
      base += parts[c].vertices.size();
    }
    return (dir / name).string();
  };
  const TriangleMesh unit = test::loadTestMesh("sphere.obj");
  const auto sphere = [&](double radius, const Vec3& centre) {
    TriangleMesh m = unit;
    for (Vec3& v : m.vertices) v = centre + radius * v;
    return m;
  };

  // Two separate balls of the same size, the second wound inward: the signed volumes
  // cancel, and each ball must still be solid.
  {
    TriangleMesh mesh = importMesh(writeObj("two.obj", {sphere(0.5, {-1.5, 0, 0}), sphere(0.5, {1.5, 0, 0})}, {false, true}));
    const MeshReport report = prepareProxyMesh(mesh);
    INFO("components " << report.components << ", flipped " << report.flipped << ", volume " << report.signedVolume);
    CHECK(report.components == 2);
    CHECK(report.signedVolume > 0.0);  // both outward now: twice one ball's volume
    const MeshDistance distance(mesh);
    CHECK(distance.query({-1.5, 0, 0}).signedDistance == Approx(-0.5).epsilon(0.02));
    CHECK(distance.query({1.5, 0, 0}).signedDistance == Approx(-0.5).epsilon(0.02));
    CHECK(distance.query({0, 0, 0}).signedDistance > 0.0);
  }
  // A hollow ball: the outer shell outward, the cavity's shell wound into the cavity. Its
  // negative volume is right, not a fault to flip.
  {
    TriangleMesh mesh = importMesh(writeObj("hollow.obj", {sphere(1.0, Vec3::Zero()), sphere(0.5, Vec3::Zero())}, {false, true}));
    const MeshReport report = prepareProxyMesh(mesh);
    CHECK(report.components == 2);
    CHECK(!report.flipped);
    const MeshDistance distance(mesh);
    CHECK(distance.query(Vec3::Zero()).signedDistance == Approx(0.5).epsilon(0.02));  // in the cavity: outside
    CHECK(distance.query({0.75, 0, 0}).signedDistance == Approx(-0.25).epsilon(0.05));  // in the wall: inside
    CHECK(distance.query({2, 0, 0}).signedDistance > 0.0);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("overlapping closed parts give their union's signed distance, with no buried sheets", "[field][mesh]") {
  // A box [-1,1]^3 and a ball of radius 0.8 centred on the box's +x face, in one file: the
  // ball's first vertex lies inside the box, some of its vertices outside.
  const TriangleMesh box = test::loadTestMesh("box.obj");
  TriangleMesh ball = test::loadTestMesh("sphere.obj");
  for (Vec3& v : ball.vertices) v = Vec3(1.0, 0.0, 0.0) + 0.8 * v;
  TriangleMesh both = box;
  const std::uint32_t base = static_cast<std::uint32_t>(both.vertices.size());
  both.vertices.insert(both.vertices.end(), ball.vertices.begin(), ball.vertices.end());
  for (const auto& t : ball.triangles) both.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  const MeshReport report = prepareProxyMesh(both);
  CHECK(report.components == 2);
  CHECK(!report.flipped);  // the ball overlaps the box; it is not a cavity's wall
  const MeshDistance distance(both);
  CHECK(distance.sign().method == SignMethod::Pseudonormal);
  CHECK(distance.sign().reason.find("union") != std::string::npos);

  // The reference: each part's signed distance by brute force, its sign from that part's
  // winding number, and the least of the two.
  const auto partDistance = [](const TriangleMesh& part, const Vec3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < part.triangles.size(); ++t)
      best = std::min(best, (p - closestPointOnTriangle(p, part.corner(t, 0), part.corner(t, 1), part.corner(t, 2)).point).norm());
    return test::windingNumber(part, p) > 0.5 ? -best : best;
  };
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int insideBoth = 0, nearBuried = 0;
  for (int n = 0; n < 3000; ++n) {
    // Half the points in the overlap's neighbourhood, where the buried faces are.
    const Vec3 p = n % 2 == 0 ? Vec3(1.0 + 0.9 * u(rng), 0.9 * u(rng), 0.9 * u(rng)) : Vec3(2.2 * u(rng), 1.5 * u(rng), 1.5 * u(rng));
    const double reference = std::min(partDistance(box, p), partDistance(ball, p));
    const MeshDistanceResult r = distance.query(p);
    INFO("at " << p.transpose());
    CHECK(r.signedDistance == Approx(reference).margin(1e-12));
    CHECK(distance.queryBruteForce(p).signedDistance == Approx(reference).margin(1e-12));
    const double toBoxFaces = std::abs(partDistance(box, p)), toBallFaces = std::abs(partDistance(ball, p));
    if (partDistance(box, p) < 0.0 && partDistance(ball, p) < 0.0) ++insideBoth;
    // Inside the union, near a face of one part buried in the other: the soup's distance
    // would be that face's, and its sign the buried part's.
    if (reference < -0.1 && std::min(toBoxFaces, toBallFaces) < 0.05) {
      ++nearBuried;
      CHECK(r.signedDistance < -0.1);
    }
  }
  INFO("inside both " << insideBoth << ", near a buried face " << nearBuried);
  CHECK(insideBoth > 300);
  CHECK(nearBuried > 50);
}
