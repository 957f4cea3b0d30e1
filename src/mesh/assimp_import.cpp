#include "mesh/assimp_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <array>
#include <cmath>
#include <memory>
#include <new>
#include <set>

#include "util/error.h"
#include "util/file_extension.h"

namespace overcoat {
namespace {

// Only the importers that claim the file's extension may read it. Otherwise assimp sniffs the
// content of a file its extension's importer refused and hands it to any other: a PLY
// named .glb reached the PLY reader past the header checks above and hung it (fuzz
// finding 6, docs/hardening.md). Returns how many are left.
std::size_t keepImportersFor(Assimp::Importer& importer, const std::string& extension) {
  for (std::size_t i = importer.GetImporterCount(); i-- > 0;) {
    Assimp::BaseImporter* reader = importer.GetImporter(i);
    std::set<std::string> extensions;
    reader->GetExtensionList(extensions);
    if (extensions.count(extension)) continue;
    // Ogre names its meshes NAME.mesh.xml; XGL's content is XML, and its own sample is a .xml.
    if (extension == "xml" && (extensions.count("mesh.xml") || extensions.count("xgl"))) continue;
    importer.UnregisterLoader(reader);  // hands it back without deleting it
    delete reader;
  }
  return importer.GetImporterCount();
}

}  // namespace

ImportedMesh importWithAssimp(const std::string& path, std::size_t maxTriangles) {
  std::string extension = lowerExtension(path);
  if (!extension.empty()) extension.erase(0, 1);  // assimp lists extensions without the dot
  auto importer = std::make_unique<Assimp::Importer>();
  if (keepImportersFor(*importer, extension) == 0)
    throw FormatError(path, "", extension.empty() ? "has no extension to name its format (.obj, .off, .ply, .stl, .gltf, .glb, .fbx, ...)"
                                                  : "no importer reads '." + extension + "' files");
  // The node transforms are applied below rather than by aiProcess_PreTransformVertices,
  // which asserts or crashes on the scene graphs some exporters write (a light without its
  // node, a null child).
  // Lines and points carry no surface: they are skipped below (aiProcess_SortByPType would
  // drop them, but refuses a file for one empty mesh).
  const unsigned flags = aiProcess_Triangulate | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer->ReadFile(path, flags);
  if (!scene && std::string(importer->GetErrorString()).rfind("Validation failed", 0) == 0) {
    // assimp's validation refuses whole files for parts it reads fine: an STL solid with no
    // facets, a light with no node. What is read is checked below, index by index and
    // coordinate by coordinate, and the child process contains a crash. A fresh importer:
    // reading again with the one whose validation failed crashes assimp 5.2.
    importer = std::make_unique<Assimp::Importer>();
    keepImportersFor(*importer, extension);
    scene = importer->ReadFile(path, flags & ~unsigned(aiProcess_ValidateDataStructure));
  }
  if (!scene) {
    const std::string why = importer->GetErrorString();
    if (why == "std::bad_alloc") throw std::bad_alloc();  // assimp caught it: the child reports the budget
    if (why.rfind("No suitable reader found", 0) == 0)  // every reader of the extension said no at a glance
      throw FormatError(path, "", "its content is not a '." + extension + "' file (the extension chooses the reader)");
    throw FormatError(path, "", "cannot be read as a mesh: " + why);
  }
  if (scene->mNumMeshes == 0 || !scene->mMeshes) throw FormatError(path, "", "contains no meshes");

  // Where each mesh goes: once per node that holds it, under the product of the transforms
  // above that node; a mesh no node holds, as it is. A broken graph (null children, cycles)
  // is walked as far as it holds.
  struct Placement {
    unsigned mesh;
    aiMatrix4x4 worldFromMesh;
  };
  std::vector<Placement> placements;
  std::vector<bool> placed(scene->mNumMeshes, false);
  struct Pending {
    const aiNode* node;
    aiMatrix4x4 parent;
    int depth;
  };
  std::vector<Pending> stack;
  if (scene->mRootNode) stack.push_back({scene->mRootNode, aiMatrix4x4(), 0});
  std::size_t visits = 0;
  constexpr int kMaxDepth = 256;
  constexpr std::size_t kMaxVisits = 1'000'000;
  while (!stack.empty() && ++visits <= kMaxVisits) {
    const Pending at = stack.back();
    stack.pop_back();
    const aiMatrix4x4 transform = at.parent * at.node->mTransformation;
    for (unsigned i = 0; at.node->mMeshes && i < at.node->mNumMeshes; ++i)
      if (at.node->mMeshes[i] < scene->mNumMeshes) {
        placements.push_back({at.node->mMeshes[i], transform});
        placed[at.node->mMeshes[i]] = true;
      }
    if (at.depth < kMaxDepth)
      for (unsigned c = 0; at.node->mChildren && c < at.node->mNumChildren; ++c)
        if (at.node->mChildren[c]) stack.push_back({at.node->mChildren[c], transform, at.depth + 1});
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    if (!placed[m]) placements.push_back({m, aiMatrix4x4()});

  std::size_t triangleCount = 0, vertexCount = 0;
  for (const Placement& place : placements) {
    const aiMesh* am = scene->mMeshes[place.mesh];
    if (!am) continue;
    triangleCount += am->mNumFaces;
    vertexCount += am->mNumVertices;
    if (triangleCount > maxTriangles) break;
  }
  if (triangleCount > maxTriangles)
    throw FormatError(path, "", std::to_string(triangleCount) + " triangles exceed the limit of " +
                                    std::to_string(maxTriangles));
  if (vertexCount > 3 * maxTriangles + 3)
    throw FormatError(path, "", std::to_string(vertexCount) + " vertices exceed the limit of " +
                                    std::to_string(3 * maxTriangles + 3));

  ImportedMesh imported;
  TriangleMesh& mesh = imported.mesh;
  mesh.vertices.reserve(vertexCount);
  mesh.triangles.reserve(triangleCount);
  std::size_t points = 0, lines = 0, other = 0;  // faces that carry no surface, dropped
  for (const Placement& place : placements) {
    const unsigned m = place.mesh;
    const aiMesh* am = scene->mMeshes[m];
    if (!am || !am->mVertices || (am->mNumFaces > 0 && !am->mFaces)) continue;
    const std::uint32_t base = static_cast<std::uint32_t>(mesh.vertices.size());
    // A mirroring transform turns the winding inside out: swap two corners to keep it.
    const bool mirrored = place.worldFromMesh.Determinant() < 0.0f;
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D p = place.worldFromMesh * am->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw FormatError(path, "mesh " + std::to_string(m) + ", vertex " + std::to_string(v),
                          "coordinate is NaN or infinite");
      mesh.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3 || !face.mIndices) {  // points and lines left after triangulation
        ++(face.mNumIndices == 1 && face.mIndices ? points : face.mNumIndices == 2 && face.mIndices ? lines : other);
        continue;
      }
      std::array<std::uint32_t, 3> t{};
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= am->mNumVertices)
          throw FormatError(path, "mesh " + std::to_string(m) + ", face " + std::to_string(f),
                            "vertex index " + std::to_string(face.mIndices[k]) + " out of range");
        t[k] = base + face.mIndices[k];
      }
      if (mirrored) std::swap(t[1], t[2]);
      mesh.triangles.push_back(t);
    }
  }
  if (points + lines + other > 0)
    imported.warnings.push_back(path + ": " + std::to_string(points) + " points, " + std::to_string(lines) + " lines and " +
                                std::to_string(other) + " faces without three corners carry no surface; dropped");
  return imported;
}


}  // namespace overcoat
