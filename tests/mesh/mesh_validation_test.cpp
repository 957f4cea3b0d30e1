#include <catch2/catch.hpp>

#include "test_meshes.h"

using namespace overcoat;
using overcoat::test::dataPath;

TEST_CASE("closed test solids validate as closed, manifold, oriented and outward", "[mesh]") {
  for (const std::string& name : test::closedTestMeshes()) {
    INFO(name);
    TriangleMesh mesh = importMesh(dataPath("meshes/" + name));
    const MeshReport r = validateMesh(mesh);
    CHECK(r.closed);
    CHECK(r.manifold);
    CHECK(r.oriented);
    CHECK(r.outward);
    CHECK(r.degenerate == 0);
    CHECK(r.components == 1);
    CHECK(r.warnings.empty());
  }
}

TEST_CASE("an inward mesh is flipped and the report says so", "[mesh]") {
  TriangleMesh mesh = importMesh(dataPath("meshes/sphere_inward.obj"));
  CHECK(signedVolume(mesh) < 0.0);
  const MeshReport r = prepareProxyMesh(mesh);
  CHECK(r.flipped);
  CHECK(r.outward);
  CHECK(signedVolume(mesh) > 0.0);
  CHECK(r.signedVolume == Approx(4.0 / 3.0 * M_PI).epsilon(0.02));
}

TEST_CASE("an open mesh loads with a warning naming its boundary edges", "[mesh]") {
  TriangleMesh mesh = importMesh(dataPath("meshes/sphere_open.obj"));
  const MeshReport r = prepareProxyMesh(mesh);
  CHECK_FALSE(r.closed);
  CHECK_FALSE(r.outward);
  CHECK_FALSE(r.flipped);
  CHECK(r.boundaryEdges > 0);
  REQUIRE_FALSE(r.warnings.empty());
  CHECK(r.warnings[0].find(std::to_string(r.boundaryEdges) + " boundary edges") != std::string::npos);
  CHECK(r.warnings[0].find("signed by the winding number") != std::string::npos);
}

TEST_CASE("non-manifold edges, misoriented edges and degenerate triangles are counted", "[mesh]") {
  TriangleMesh fan;  // three triangles sharing edge 0-1
  fan.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fan.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const MeshReport nm = validateMesh(fan);
  CHECK(nm.nonManifoldEdges == 1);
  CHECK_FALSE(nm.manifold);
  CHECK_FALSE(nm.closed);

  TriangleMesh box = importMesh(dataPath("meshes/box.obj"));
  std::swap(box.triangles[0][1], box.triangles[0][2]);  // one face turned over
  const MeshReport mis = validateMesh(box);
  CHECK_FALSE(mis.oriented);
  CHECK(mis.misorientedEdges == 3);
  TriangleMesh flippedCopy = box;
  CHECK_FALSE(prepareProxyMesh(flippedCopy).flipped);  // inconsistent: never flipped blindly

  TriangleMesh degenerate;
  degenerate.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  degenerate.triangles = {{0, 1, 2}, {0, 0, 3}, {0, 1, 3}};
  const MeshReport d = validateMesh(degenerate);
  CHECK(d.degenerate == 2);
}
