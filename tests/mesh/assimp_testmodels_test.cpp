// Debian's assimp-testmodels: meshes no one here made. Every file that assimp itself reads
// as triangles opens as a proxy, and every other one is refused with a message naming it.
// Runs when the package is installed (scripts/setup.sh installs it); says so when it is not.

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <assimp/Importer.hpp>
#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "mesh/mesh_import.h"
#include "util/error.h"

using namespace overcoat;

namespace {

const std::filesystem::path kModels = "/usr/share/assimp/models";

// Textures, materials, shaders, buffers and notes beside the models.
bool isModelFile(const std::filesystem::path& p) {
  static const std::set<std::string> notModels = {".png", ".jpg", ".jpeg", ".tga", ".bmp", ".dds", ".gif", ".tif",
                                                  ".txt", ".mtl", ".glsl", ".bin", ".md",  ".html", ".pdf", ".ktx"};
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return !ext.empty() && !notModels.count(ext);
}

// The triangles assimp reads from the file with triangulation and nothing else, in a child
// process limited to 20 s and 2 GiB (some of these files hang or crash it); -1 when it
// cannot read it.
long assimpOwnTriangles(const std::string& path) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::close(fds[0]);
    ::alarm(20);
    const rlimit memory{2ul << 30, 2ul << 30};
    ::setrlimit(RLIMIT_AS, &memory);
    long triangles = -1;
    Assimp::Importer importer;
    if (const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate)) {
      triangles = 0;
      for (unsigned m = 0; m < scene->mNumMeshes; ++m)
        for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces; ++f) triangles += scene->mMeshes[m]->mFaces[f].mNumIndices == 3;
    }
    const ssize_t written = ::write(fds[1], &triangles, sizeof triangles);
    ::_exit(written == sizeof triangles ? 0 : 1);
  }
  ::close(fds[1]);
  long triangles = -1;
  const ssize_t got = ::read(fds[0], &triangles, sizeof triangles);
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return got == sizeof triangles && WIFEXITED(status) && WEXITSTATUS(status) == 0 ? triangles : -1;
}

// Files assimp reads triangles from that we refuse on purpose, with what our message says:
// assimp reads past what is not a number, or a face list that stops short, as if it were
// data; and a proxy cannot have infinite coordinates.
const std::map<std::string, std::string> kRefusedByDesign = {
    {"OBJ/number_formats.obj", "line 11: expected three numbers after 'v', found '3.1+e2'"},
    {"OFF/invalid.off", "line 6: expected a face's corner count"},
    {"glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "coordinate is NaN or infinite"},
};

}  // namespace

TEST_CASE("every assimp test model that assimp reads as triangles opens, the others are refused clearly",
          "[mesh][import][testmodels]") {
  if (!std::filesystem::is_directory(kModels)) {
    WARN("assimp-testmodels is not installed (" << kModels << "): nothing to check");
    return;
  }
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kModels))
    if (entry.is_regular_file() && isModelFile(entry.path())) files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() > 300);

  MeshImportOptions options;
  options.assimpChild = makeAssimpChild();
  options.importerSeconds = 20.0;
  std::size_t opened = 0, refused = 0, refusedByDesign = 0, readableByAssimp = 0;
  for (const std::string& file : files) {
    INFO(file);
    const long theirs = assimpOwnTriangles(file);
    readableByAssimp += theirs > 0 ? 1 : 0;
    try {
      const TriangleMesh mesh = importMesh(file, options);
      ++opened;
      CHECK(!mesh.triangles.empty());
    } catch (const Error& e) {
      ++refused;
      INFO("refused: " << e.what() << "; assimp alone reads " << theirs << " triangles");
      const auto byDesign = kRefusedByDesign.find(std::filesystem::relative(file, kModels).string());
      if (byDesign != kRefusedByDesign.end()) {
        ++refusedByDesign;
        CHECK(std::string(e.what()).find(byDesign->second) != std::string::npos);
      } else {
        CHECK(theirs <= 0);
      }
      CHECK(std::string(e.what()).find(file) != std::string::npos);
    }
  }
  std::cout << "assimp-testmodels: " << files.size() << " model files, " << opened << " open, " << refused
            << " refused with a message (" << refusedByDesign << " of them on purpose); assimp alone reads triangles from "
            << readableByAssimp << "\n";
  CHECK(opened + refused == files.size());
  CHECK(refusedByDesign == kRefusedByDesign.size());
  CHECK(opened + refusedByDesign >= readableByAssimp);
}
