#include "mesh/mesh_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unordered_map>

#include "mesh/obj_reader.h"
#include "mesh/off_reader.h"
#include "util/error.h"

namespace overcoat {
namespace {

struct Vec3Hash {
  std::size_t operator()(const Vec3& v) const {
    std::size_t h = 1469598103934665603ull;
    for (int k = 0; k < 3; ++k) {
      const double c = v[k] == 0.0 ? 0.0 : v[k];  // +0 and -0 weld together
      std::uint64_t bits;
      static_assert(sizeof bits == sizeof c);
      std::memcpy(&bits, &c, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return h;
  }
};

void checkReadableFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw IoError(path, "", "no such file");
  if (fs::is_directory(st)) throw IoError(path, "", "is a directory, not a mesh file");
  if (!fs::is_regular_file(st)) throw IoError(path, "", "is not a regular file");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw IoError(path, "", "cannot be opened for reading");
  if (fs::file_size(path, ec) == 0) throw FormatError(path, "", "file is empty");
}

bool hasExtension(const std::string& path, const std::string& ext) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ext;
}

TriangleMesh importWithAssimp(const std::string& path, const MeshImportOptions& options);

}  // namespace

std::size_t weldVertices(TriangleMesh& mesh) {
  std::unordered_map<Vec3, std::uint32_t, Vec3Hash> index;
  index.reserve(mesh.vertices.size());
  std::vector<std::uint32_t> remap(mesh.vertices.size());
  std::vector<Vec3> welded;
  welded.reserve(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    Vec3 key = mesh.vertices[i];
    for (int k = 0; k < 3; ++k)
      if (key[k] == 0.0) key[k] = 0.0;
    auto [it, inserted] = index.try_emplace(key, static_cast<std::uint32_t>(welded.size()));
    if (inserted) welded.push_back(mesh.vertices[i]);
    remap[i] = it->second;
  }
  // Drop vertices no triangle uses, keeping first-use order stable.
  std::vector<char> used(welded.size(), 0);
  for (auto& t : mesh.triangles)
    for (auto& v : t) used[v = remap[v]] = 1;
  std::vector<std::uint32_t> compact(welded.size());
  std::vector<Vec3> out;
  out.reserve(welded.size());
  for (std::size_t i = 0; i < welded.size(); ++i)
    if (used[i]) {
      compact[i] = static_cast<std::uint32_t>(out.size());
      out.push_back(welded[i]);
    }
  for (auto& t : mesh.triangles)
    for (auto& v : t) v = compact[v];
  const std::size_t removed = mesh.vertices.size() - out.size();
  mesh.vertices = std::move(out);
  return removed;
}

TriangleMesh importMesh(const std::string& path, const MeshImportOptions& options) {
  checkReadableFile(path);
  TriangleMesh mesh = hasExtension(path, ".off")   ? readOff(path, options.maxTriangles)
                      : hasExtension(path, ".obj") ? readObj(path, options.maxTriangles)
                                                   : importWithAssimp(path, options);
  if (mesh.triangles.empty()) throw FormatError(path, "", "contains no triangles");
  weldVertices(mesh);
  transformMesh(mesh, options.worldFromMesh);
  for (const Vec3& v : mesh.vertices)
    if (!v.allFinite()) throw FormatError(path, "transform", "produces NaN or infinite coordinates");
  return mesh;
}

namespace {

TriangleMesh importWithAssimp(const std::string& path, const MeshImportOptions& options) {
  Assimp::Importer importer;
  // Lines and points carry no surface: drop them instead of failing the whole import.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_LINE | aiPrimitiveType_POINT);
  const unsigned flags = aiProcess_Triangulate | aiProcess_PreTransformVertices |
                         aiProcess_SortByPType | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (!scene) throw FormatError(path, "", std::string("cannot be read as a mesh: ") + importer.GetErrorString());
  if (scene->mNumMeshes == 0) throw FormatError(path, "", "contains no meshes");

  std::size_t triangleCount = 0, vertexCount = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    triangleCount += scene->mMeshes[m]->mNumFaces;
    vertexCount += scene->mMeshes[m]->mNumVertices;
  }
  if (triangleCount > options.maxTriangles)
    throw FormatError(path, "", std::to_string(triangleCount) + " triangles exceed the limit of " +
                                    std::to_string(options.maxTriangles));

  TriangleMesh mesh;
  mesh.vertices.reserve(vertexCount);
  mesh.triangles.reserve(triangleCount);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    const std::uint32_t base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw FormatError(path, "mesh " + std::to_string(m) + ", vertex " + std::to_string(v),
                          "coordinate is NaN or infinite");
      mesh.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left after triangulation
      std::array<std::uint32_t, 3> t{};
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= am->mNumVertices)
          throw FormatError(path, "mesh " + std::to_string(m) + ", face " + std::to_string(f),
                            "vertex index " + std::to_string(face.mIndices[k]) + " out of range");
        t[k] = base + face.mIndices[k];
      }
      mesh.triangles.push_back(t);
    }
  }
  return mesh;
}

}  // namespace

}  // namespace overcoat
