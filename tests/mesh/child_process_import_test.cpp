#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "mesh/child_process_import.h"
#include "mesh/mesh_import.h"
#include "test_meshes.h"
#include "util/error.h"

using namespace overcoat;

namespace {

TriangleMesh tetrahedron() {
  TriangleMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.1, 0.2, 1.0 / 3.0)};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  return m;
}

}  // namespace

TEST_CASE("a child's mesh comes back bit for bit", "[mesh][child]") {
  const TriangleMesh m = importInChildProcess("tet", [] { return tetrahedron(); });
  const TriangleMesh expected = tetrahedron();
  REQUIRE(m.vertices == expected.vertices);
  REQUIRE(m.triangles == expected.triangles);
  // An empty mesh too (the caller decides that it is an error).
  REQUIRE(importInChildProcess("empty", [] { return TriangleMesh(); }).triangles.empty());
}

TEST_CASE("a mesh of many megabytes comes back whole through the socket", "[mesh][child]") {
  // Larger than one read of the parent (64 KiB) and than a socket buffer: the report arrives in pieces.
  TriangleMesh big;
  for (std::uint32_t i = 0; i < 150000; ++i) {
    big.vertices.emplace_back(i * 0.5, -1.0 * i, 1.0 / (i + 1));
    big.triangles.push_back({i, (i + 1) % 150000, (i + 7) % 150000});
  }
  const TriangleMesh back = importInChildProcess("big.ply", [&] { return big; });
  REQUIRE(back.vertices == big.vertices);
  REQUIRE(back.triangles == big.triangles);
}

TEST_CASE("a child's vertex index out of range is refused, not used", "[mesh][child]") {
  REQUIRE_THROWS_WITH(importInChildProcess("corrupt.stl",
                                           [] {
                                             TriangleMesh m = tetrahedron();
                                             m.triangles[2][1] = 4;  // one past the last vertex
                                             return m;
                                           }),
                      Catch::Contains("corrupt.stl") && Catch::Contains("out of range"));
}

TEST_CASE("a child's typed error is rethrown with its file, place and problem", "[mesh][child]") {
  try {
    importInChildProcess("x.fbx", []() -> TriangleMesh { throw FormatError("x.fbx", "line 2", "unexpected token"); });
    FAIL("no error");
  } catch (const FormatError& e) {
    REQUIRE(e.file() == "x.fbx");
    REQUIRE(e.where() == "line 2");
    REQUIRE(e.problem() == "unexpected token");
  }
  REQUIRE_THROWS_AS(importInChildProcess("y.ply", []() -> TriangleMesh { throw IoError("y.ply", "", "gone"); }), IoError);
  REQUIRE_THROWS_WITH(importInChildProcess("z.glb", []() -> TriangleMesh { throw std::runtime_error("boom"); }),
                      Catch::Contains("z.glb") && Catch::Contains("boom"));
}

TEST_CASE("a child that never returns is killed at the time limit", "[mesh][child]") {
  const auto start = std::chrono::steady_clock::now();
  ChildImportLimits limits;
  limits.seconds = 0.5;
  REQUIRE_THROWS_WITH(importInChildProcess("loop.glb",
                                           []() -> TriangleMesh {
                                             for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
                                           },
                                           limits),
                      Catch::Contains("loop.glb") && Catch::Contains("did not finish within 0.5 s"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  REQUIRE(seconds < 5.0);
}

TEST_CASE("a child that crashes is a FormatError, and the caller goes on", "[mesh][child]") {
  REQUIRE_THROWS_WITH(importInChildProcess("crash.fbx",
                                           []() -> TriangleMesh {
                                             ::raise(SIGSEGV);
                                             return {};
                                           }),
                      Catch::Contains("crash.fbx") && Catch::Contains("crashed") && Catch::Contains("signal 11"));
  REQUIRE(importInChildProcess("after", [] { return tetrahedron(); }).triangles.size() == 4);
}

#if !(defined(__SANITIZE_ADDRESS__) || (defined(__has_feature) && __has_feature(address_sanitizer)))
TEST_CASE("a child past its memory budget is refused, not an out-of-memory kill", "[mesh][child]") {
  ChildImportLimits limits;
  limits.extraBytes = 64u << 20;
  REQUIRE_THROWS_WITH(importInChildProcess("huge.fbx",
                                           []() -> TriangleMesh {
                                             std::vector<char> big(1u << 30, 1);  // 1 GiB
                                             TriangleMesh m;
                                             m.vertices.resize(big[12345]);
                                             return m;
                                           },
                                           limits),
                      Catch::Contains("huge.fbx") && Catch::Contains("memory"));
}
#endif

TEST_CASE("a bad time limit is an argument error", "[mesh][child]") {
  ChildImportLimits limits;
  limits.seconds = 0.0;
  REQUIRE_THROWS_AS(importInChildProcess("t", [] { return tetrahedron(); }, limits), ArgumentError);
}

namespace {

// A mesh whose first vertex says which process made it.
TriangleMesh fromProcess() {
  TriangleMesh m = tetrahedron();
  m.vertices[0].x() = static_cast<double>(::getpid());
  return m;
}

}  // namespace

TEST_CASE("a long-lived child serves import after import in one process", "[mesh][child]") {
  ImportChild child([](const std::string& path, std::size_t maxTriangles) {
    if (path == "bad.ply") throw FormatError(path, "line 3", "no faces");
    TriangleMesh m = fromProcess();
    m.triangles.resize(std::min<std::size_t>(maxTriangles, m.triangles.size()));
    return ImportedMesh{m, {path + ": a warning"}};
  }, 0);
  std::vector<std::string> warnings;
  const TriangleMesh first = child.import("a.ply", 4, 10.0, &warnings);
  REQUIRE(first.vertices[0].x() != static_cast<double>(::getpid()));  // not made here
  REQUIRE(warnings == std::vector<std::string>{"a.ply: a warning"});  // the child's warnings come back
  REQUIRE(first.triangles.size() == 4);
  REQUIRE(child.import("b.ply", 2, 10.0).triangles.size() == 2);      // the request's own limit
  REQUIRE_THROWS_WITH(child.import("bad.ply", 4, 10.0), Catch::Contains("bad.ply") && Catch::Contains("no faces"));
  REQUIRE(child.import("c.ply", 4, 10.0).vertices[0].x() == first.vertices[0].x());  // the same child
}

TEST_CASE("after a crash or a hang a long-lived child is replaced, and the next file imports", "[mesh][child]") {
  ImportChild child([](const std::string& path, std::size_t) {
    if (path == "crash.fbx") ::raise(SIGSEGV);
    if (path == "loop.glb")
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    return ImportedMesh{fromProcess(), {}};
  }, 0);
  const double firstPid = child.import("a.fbx", 4, 10.0).vertices[0].x();
  REQUIRE_THROWS_WITH(child.import("crash.fbx", 4, 10.0), Catch::Contains("crash.fbx") && Catch::Contains("signal 11"));
  const double secondPid = child.import("b.fbx", 4, 10.0).vertices[0].x();
  REQUIRE(secondPid != firstPid);
  REQUIRE_THROWS_WITH(child.import("loop.glb", 4, 0.3), Catch::Contains("loop.glb") && Catch::Contains("within 0.3 s"));
  const double thirdPid = child.import("c.fbx", 4, 10.0).vertices[0].x();
  REQUIRE(thirdPid != secondPid);
  // One killed from outside between imports is replaced without blaming the next file.
  ::kill(static_cast<pid_t>(thirdPid), SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  REQUIRE(child.import("d.fbx", 4, 10.0).triangles.size() == 4);
  REQUIRE_THROWS_AS(child.import("e.fbx", 4, 0.0), ArgumentError);
}

TEST_CASE("a mesh file reads the same through a long-lived assimp child as through a fresh one", "[mesh][child]") {
  MeshImportOptions shared;
  shared.assimpChild = makeAssimpChild();
  for (const char* name : {"sphere.ply", "sphere.stl", "sphere.gltf", "sphere.ply"}) {
    const std::string path = test::dataPath(std::string("meshes/") + name);
    INFO(path);
    const TriangleMesh fresh = importMesh(path);
    const TriangleMesh kept = importMesh(path, shared);
    REQUIRE(kept.vertices == fresh.vertices);
    REQUIRE(kept.triangles == fresh.triangles);
  }
}

namespace {

// OVERCOAT_IMPORT_HELPER set for a scope, and unset after it whatever happens in it.
struct HelperOverride {
  explicit HelperOverride(const std::string& path) { ::setenv("OVERCOAT_IMPORT_HELPER", path.c_str(), 1); }
  ~HelperOverride() { ::unsetenv("OVERCOAT_IMPORT_HELPER"); }
  HelperOverride(const HelperOverride&) = delete;
  HelperOverride& operator=(const HelperOverride&) = delete;
};

}  // namespace

TEST_CASE("assimp's formats are read in the helper executable, which a missing or broken one names", "[mesh][child]") {
  const std::string path = test::dataPath("meshes/sphere.ply");
  const std::size_t triangles = importMesh(path).triangles.size();
  REQUIRE(triangles > 0);
  // importMesh starts the helper OVERCOAT_IMPORT_HELPER names, not a fork of this process;
  // one that is missing, or runs but never serves (another program, or a helper missing a
  // library), is the helper's fault, not the file's.
  for (const auto& [helper, problem] : {std::pair<std::string, std::string>{"/nonexistent/overcoat-import", "No such file"},
                                        {"/bin/true", "stopped before it was ready"}}) {
    INFO(helper);
    const HelperOverride chosen(helper);
    try {
      importMesh(path);
      FAIL("the import ran without a working helper");
    } catch (const IoError& e) {
      CHECK(e.file() == helper);
      CHECK(std::string(e.what()).find(problem) != std::string::npos);
      CHECK(std::string(e.what()).find("sphere.ply") != std::string::npos);
    }
  }
  const HelperOverride built(OVERCOAT_IMPORT_HELPER_FOR_TESTS);
  CHECK(importMesh(path).triangles.size() == triangles);
}

TEST_CASE("the helper refuses a command line that is not its parent's", "[mesh][child]") {
  for (const char* args : {"", " --serve-fd", " --serve-fd x --extra-bytes 0", " --serve-fd 3 --extra-bytes -1",
                           " --serve-fd 3 --extra-bytes 0 more"}) {
    INFO("overcoat-import" << args);
    const std::string command = "'" + std::string(OVERCOAT_IMPORT_HELPER_FOR_TESTS) + "'" + args + " 2>/dev/null";
    const int status = std::system(command.c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
  }
}

TEST_CASE("points and lines in an assimp format are dropped with a count", "[mesh][child]") {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("overcoat_points_and_lines_" + std::to_string(::getpid()) + ".ply")).string();
  {
    std::ofstream out(path);
    out << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 7\nproperty list uchar int vertex_indices\nend_header\n"
           "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
           "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n2 0 1\n2 1 2\n1 3\n";
  }
  std::vector<std::string> warnings;
  MeshImportOptions options;
  options.warnings = &warnings;
  const TriangleMesh mesh = importMesh(path, options);
  CHECK(mesh.triangles.size() == 4);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find(path) != std::string::npos);
  CHECK(warnings[0].find("1 points, 2 lines") != std::string::npos);
  std::filesystem::remove(path);
}
