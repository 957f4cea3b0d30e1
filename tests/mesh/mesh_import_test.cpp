#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "test_meshes.h"
#include "util/error.h"

using namespace overcoat;
using overcoat::test::dataPath;

namespace {

std::filesystem::path scratchDir() {
  const auto dir = std::filesystem::temp_directory_path() / ("overcoat_mesh_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

void writeFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A mesh fuzz corpus entry as the file it stands for, `name` in the scratch folder: the
// entry's first byte picks the format, the rest is the file.
std::filesystem::path corpusEntryAsFile(const std::string& entry, const std::string& name) {
  const std::string bytes = readFile(dataPath("../tests/fuzz/corpus/mesh/" + entry));
  REQUIRE(bytes.size() > 1);
  const auto path = scratchDir() / name;
  writeFile(path, bytes.substr(1));
  return path;
}

}  // namespace

TEST_CASE("every bundled format of the sphere imports to the same welded closed mesh", "[mesh]") {
  for (const char* name : {"sphere.obj", "sphere.off", "sphere.ply", "sphere.stl", "sphere.gltf"}) {
    INFO(name);
    TriangleMesh mesh = importMesh(dataPath(std::string("meshes/") + name));
    const MeshReport r = prepareProxyMesh(mesh);
    CHECK(r.vertices == 642);  // STL stores corners per triangle: welding must merge them
    CHECK(r.triangles == 1280);
    CHECK(r.closed);
    CHECK(r.manifold);
    CHECK(r.oriented);
    CHECK(r.outward);
    CHECK_FALSE(r.flipped);
    CHECK(r.components == 1);
    CHECK(r.bbox.hi.x() == Approx(1.0).epsilon(1e-6));
  }
}

TEST_CASE("FBX and GLB written by assimp import back", "[mesh]") {
  // Export the OBJ sphere through assimp's own exporters, then import with ours.
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(dataPath("meshes/sphere.obj"), 0);
  REQUIRE(scene);
  Assimp::Exporter exporter;
  const auto dir = scratchDir();
  for (const auto& [format, ext] : std::vector<std::pair<std::string, std::string>>{{"fbxa", "fbx"}, {"glb2", "glb"}}) {
    INFO(format);
    const std::string path = (dir / ("sphere." + ext)).string();
    REQUIRE(exporter.Export(scene, format, path) == aiReturn_SUCCESS);
    TriangleMesh mesh = importMesh(path);
    const MeshReport r = prepareProxyMesh(mesh);
    CHECK(r.triangles == 1280);
    CHECK(r.vertices == 642);
    CHECK(r.closed);
    CHECK(r.outward);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("the proxy transform is applied, and a mirror keeps the mesh outward", "[mesh]") {
  MeshImportOptions options;
  options.worldFromMesh = Mat4::Identity();
  options.worldFromMesh.topLeftCorner<3, 3>() *= 2.0;
  options.worldFromMesh(0, 3) = 5.0;
  TriangleMesh moved = importMesh(dataPath("meshes/sphere.obj"), options);
  const Aabb b = moved.bounds();
  CHECK(b.lo.x() == Approx(3.0).epsilon(1e-6));
  CHECK(b.hi.x() == Approx(7.0).epsilon(1e-6));

  options.worldFromMesh = Mat4::Identity();
  options.worldFromMesh(0, 0) = -1.0;  // mirror in x
  TriangleMesh mirrored = importMesh(dataPath("meshes/sphere.obj"), options);
  CHECK(signedVolume(mirrored) > 0.0);
}

TEST_CASE("all meshes of a file are merged", "[mesh]") {
  TriangleMesh mesh = importMesh(dataPath("meshes/two_spheres.obj"));
  const MeshReport r = validateMesh(mesh);
  CHECK(r.triangles == 640);
  CHECK(r.components == 2);
  CHECK(r.closed);
}

TEST_CASE("bad mesh files are a clear error naming the file", "[mesh]") {
  const auto dir = scratchDir();
  const std::string empty = (dir / "empty.obj").string();
  writeFile(empty, "");
  const std::string garbage = (dir / "garbage.stl").string();
  std::string noise(512, '\0');
  for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = static_cast<char>((i * 2654435761u) >> 13);
  writeFile(garbage, noise);
  const std::string truncated = (dir / "truncated.stl").string();
  writeFile(truncated, readFile(dataPath("meshes/sphere.stl")).substr(0, 700));
  const std::string truncatedPly = (dir / "truncated.ply").string();
  writeFile(truncatedPly, readFile(dataPath("meshes/sphere.ply")).substr(0, 900));
  const std::string noTriangles = (dir / "points.obj").string();
  writeFile(noTriangles, "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  const std::string nanCoords = (dir / "nan.off").string();
  writeFile(nanCoords, "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const std::string badIndex = (dir / "badindex.off").string();
  writeFile(badIndex, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");

  struct Case {
    std::string path, needle;
  };
  const std::vector<Case> cases = {
      {(dir / "missing.obj").string(), "no such file"},
      {dir.string(), "is a directory"},
      {empty, "empty"},
      {garbage, ""},
      {truncated, ""},
      {truncatedPly, ""},
      {noTriangles, ""},
      {nanCoords, ""},
      {badIndex, ""},
  };
  for (const Case& c : cases) {
    INFO(c.path);
    try {
      importMesh(c.path);
      FAIL("expected an error");
    } catch (const Error& e) {
      CHECK(e.file() == c.path);
      CHECK(std::string(e.what()).find(c.needle) != std::string::npos);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("a mesh over the triangle limit is refused before it is loaded", "[mesh]") {
  MeshImportOptions options;
  options.maxTriangles = 100;
  CHECK_THROWS_AS(importMesh(dataPath("meshes/sphere.obj"), options), FormatError);
}

TEST_CASE("welding merges bit-identical vertices only", "[mesh]") {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1e-12}};
  mesh.triangles = {{0, 1, 2}, {3, 5, 4}};
  CHECK(weldVertices(mesh) == 2);
  CHECK(mesh.vertices.size() == 4);
  CHECK(mesh.triangles[1][0] == 1);
  CHECK(mesh.triangles[1][2] == 2);
}

TEST_CASE("the OBJ reader takes polygons, relative indices and slashes, and names bad lines", "[mesh]") {
  const auto dir = scratchDir();
  const std::string good = (dir / "quad.obj").string();
  writeFile(good, "# quad\nv 0 0 0\nv 1 0 0\nvt 0 0\nv 1 1 0\nv 0 1 0 1.0\nvn 0 0 1\nf 1/1/1 2//1 -2 -1\nl 1 2\n");
  const TriangleMesh quad = importMesh(good);
  CHECK(quad.vertices.size() == 4);
  CHECK(quad.triangles.size() == 2);
  CHECK(quad.triangles[1] == std::array<std::uint32_t, 3>{0, 2, 3});

  // Points, lines, short faces carry no surface: dropped, counted in one warning; a '+' sign
  // is a number's.
  {
    const std::string path = (dir / "mixed.obj").string();
    writeFile(path, "v +0 0 0\nv 1 0 0\nv 0 +1.5 0\nf 1 2\np 1\nf 1 2 3\nl 1 2 3\nf\n");
    std::vector<std::string> warnings;
    MeshImportOptions options;
    options.warnings = &warnings;
    const TriangleMesh mixed = importMesh(path, options);
    CHECK(mixed.triangles.size() == 1);
    CHECK(mixed.vertices[2].y() == 1.5);
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0].find("4 points, lines and faces of fewer than three corners") != std::string::npos);
    CHECK(warnings[0].find("the first at line 4") != std::string::npos);
  }
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "line 4: vertex index 9 out of range"},
      {"v 0 0 0\nv 1 x 0\n", "line 2: expected three numbers"},
      {"v 0 0 0\nv 1 0 0\nf 1 2\n", "contains no triangles"},
      {"v 0 0 nan\n", "line 1: vertex coordinate is NaN"},
      {"v 0 0 0\nf 0 1 1\n", "line 2: vertex index 0 out of range"},
  };
  for (const auto& [text, message] : bad) {
    const std::string path = (dir / "bad.obj").string();
    writeFile(path, text);
    INFO(text);
    try {
      importMesh(path);
      FAIL("expected an error");
    } catch (const FormatError& e) {
      CHECK(std::string(e.what()).find(message) != std::string::npos);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("a PLY that makes assimp abort is refused, and the caller goes on", "[mesh][child]") {
  // Fuzz finding 5 (docs/hardening.md): assimp's ai_assert in TriangulateProcess aborts the
  // process on this file.
  const auto path = corpusEntryAsFile("regression_ply_assimp_abort", "assimp_abort.ply");
  REQUIRE_THROWS_WITH(importMesh(path.string()), Catch::Contains("assimp_abort.ply") && Catch::Contains("crashed"));
  REQUIRE(importMesh(dataPath("meshes/sphere.obj")).triangles.size() == 1280);
}

TEST_CASE("a file is read only by the importers of its extension", "[mesh][child]") {
  // Fuzz finding 6 (docs/hardening.md): assimp sniffs the content of a file its extension's
  // importer refuses and hands it to any other. A malformed PLY named .glb so reached the
  // PLY reader past the PLY header checks, and hung it.
  const auto dir = scratchDir();
  const auto disguised = corpusEntryAsFile("regression_glb_holding_malformed_ply", "malformed_ply.glb");
  MeshImportOptions quick;
  quick.importerSeconds = 20.0;  // the hang it was would pass this
  REQUIRE_THROWS_WITH(importMesh(disguised.string(), quick),
                      Catch::Contains("malformed_ply.glb") && !Catch::Contains("did not finish"));
  // A well-formed PLY under another format's extension is refused too, and reads as .ply.
  const std::string ply = readFile(dataPath("meshes/sphere.ply"));
  for (const char* name : {"sphere_ply.stl", "sphere_ply.fbx", "sphere_ply.glb"}) {
    INFO(name);
    writeFile(dir / name, ply);
    REQUIRE_THROWS_WITH(importMesh((dir / name).string()), Catch::Contains(name));
  }
  REQUIRE_THROWS_WITH(importMesh((dir / "sphere_ply.glb").string()), Catch::Contains("its content is not a '.glb' file"));
  writeFile(dir / "sphere", ply);
  REQUIRE_THROWS_WITH(importMesh((dir / "sphere").string()), Catch::Contains("has no extension to name its format"));
  writeFile(dir / "sphere.xyz", ply);
  REQUIRE_THROWS_WITH(importMesh((dir / "sphere.xyz").string()), Catch::Contains("no importer reads '.xyz' files"));
  writeFile(dir / "renamed.ply", ply);
  REQUIRE(importMesh((dir / "renamed.ply").string()).triangles.size() == 1280);
  std::filesystem::remove_all(dir);
}

#if !(defined(__SANITIZE_ADDRESS__) || (defined(__has_feature) && __has_feature(address_sanitizer)))
TEST_CASE("a small file cannot make the importer take much memory", "[mesh][child]") {
  // Fuzz finding 9 (docs/hardening.md): a 211-byte PLY whose face list claims 7.7 billion
  // indices makes assimp ask for 31 GB, which half of a large machine's memory would grant.
  // The child's budget also grows with the file (256 MiB + 512 bytes per byte), so this is
  // refused on any machine. (Under ASan no budget can be set: shadow memory.)
  const auto path = corpusEntryAsFile("regression_ply_face_list_31gb", "face_list.ply");
  REQUIRE_THROWS_WITH(importMesh(path.string()), Catch::Contains("face_list.ply") && Catch::Contains("memory budget"));
  // A real mesh in the same format still fits its budget.
  REQUIRE(importMesh(dataPath("meshes/sphere.ply")).triangles.size() == 1280);
}
#endif

TEST_CASE("a PLY header line no specification knows is skipped with a warning naming it", "[mesh]") {
  // Blender 2.47 wrote a bare "Created by ..." line (assimp-testmodels' PLY/Wuson.ply).
  const auto path = scratchDir() / "blender247.ply";
  writeFile(path, "ply\nformat ascii 1.0\nCreated by Blender3D 247 - www.blender.org, source file: \n"
                  "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
                  "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  std::vector<std::string> warnings;
  MeshImportOptions options;
  options.warnings = &warnings;
  const TriangleMesh mesh = importMesh(path.string(), options);
  CHECK(mesh.triangles.size() == 4);
  CHECK(mesh.vertices.size() == 4);
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Catch::Contains("blender247.ply") && Catch::Contains("header line 3") &&
                              Catch::Contains("'Created'") && Catch::Contains("skipped"));
  CHECK_NOTHROW(importMesh(path.string()));  // no warnings wanted: none kept
}
