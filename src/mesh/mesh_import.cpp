#include "mesh/mesh_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <sys/resource.h>
#include <unistd.h>

#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>

#include "mesh/child_process_import.h"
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

// The file's extension, lower case, with its dot (".ply"; "" for none).
std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

bool hasExtension(const std::string& path, const std::string& ext) { return lowerExtension(path) == ext; }

TriangleMesh importWithAssimp(const std::string& path, std::size_t maxTriangles);

// Bytes one triangle costs from import to a queryable proxy: the mesh, welding tables,
// pseudonormals, the Embree BVH and the importer's own copy (measured order of magnitude).
constexpr std::size_t kBytesPerTriangle = 512;

// The most memory assimp may take for a file, beyond what the child inherits: a base, and
// bytes per byte of the file (compressed FBX arrays inflate about 10x, and each value then
// costs the importer's scene, our copy and the report: measured order of magnitude).
constexpr unsigned long long kImporterBytesBase = 256ull << 20;
constexpr unsigned long long kImporterBytesPerFileByte = 512;

// The memory this process may use: physical memory, lowered by an address-space or data
// limit (ulimit -v / -d). Half of it goes to one mesh.
std::size_t memoryForOneMesh() {
  std::size_t bytes = static_cast<std::size_t>(::sysconf(_SC_PHYS_PAGES)) * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  for (int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    rlimit limit{};
    if (::getrlimit(resource, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
      bytes = std::min<std::size_t>(bytes, limit.rlim_cur);
  }
  return bytes / 2;
}

// The triangle limit of this import, and why: the caller's, or what memory holds.
struct TriangleLimit {
  std::size_t triangles = 0;
  std::string why;
};

TriangleLimit triangleLimit(const MeshImportOptions& options) {
  const std::size_t memory = memoryForOneMesh();
  const std::size_t byMemory = memory / kBytesPerTriangle;
  if (byMemory < options.maxTriangles) {
    std::ostringstream why;
    why << "the memory cap: " << memory / (1024 * 1024) << " MiB for one mesh at about " << kBytesPerTriangle
        << " bytes per triangle";
    return {byMemory, why.str()};
  }
  return {options.maxTriangles, "the import limit"};
}

std::string exceeds(unsigned long long count, const char* what, const TriangleLimit& limit) {
  return std::to_string(count) + " " + what + " exceed the limit of " + std::to_string(limit.triangles) + " (" +
         limit.why + ")";
}

// Formats with counts in a header (binary STL, PLY) are checked against the limit and the
// file's size before any importer allocates for them: a 100-byte file claiming a billion
// faces is refused, not read into an out-of-memory kill.
void checkDeclaredCounts(const std::string& path, const TriangleLimit& limit, std::vector<std::string>* warnings) {
  std::error_code ec;
  const unsigned long long size = std::filesystem::file_size(path, ec);
  if (ec) return;
  std::ifstream in(path, std::ios::binary);
  std::string head(static_cast<std::size_t>(std::min<unsigned long long>(size, 65536)), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));

  if (hasExtension(path, ".stl")) {
    const auto first = head.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && head.compare(first, 5, "solid") == 0) return;  // ASCII STL
    if (size < 84) throw FormatError(path, "header", "a binary STL needs 84 header bytes, the file has " + std::to_string(size));
    std::uint32_t count = 0;
    std::memcpy(&count, head.data() + 80, 4);  // little-endian on every machine we build for
    if (count > limit.triangles) throw FormatError(path, "header", exceeds(count, "triangles", limit));
    const unsigned long long needed = 84ull + 50ull * count;
    if (size < needed)
      throw FormatError(path, "header", "truncated binary STL: " + std::to_string(count) + " triangles need " +
                                            std::to_string(needed) + " bytes, the file has " + std::to_string(size));
    return;
  }
  if (hasExtension(path, ".ply")) {
    // Fuzz findings: assimp 5.2 loops forever or crashes on malformed PLY headers (no
    // end_header line, a property line with a stray word, control bytes), so the header is
    // checked line by line, strictly, before assimp sees the file.
    static const std::set<std::string> kTypes = {"char",  "uchar",  "short", "ushort", "int",    "uint",
                                                  "float", "double", "int8",  "uint8",  "int16",  "uint16",
                                                  "int32", "uint32", "float32", "float64"};
    const auto typeBytes = [](const std::string& t) -> unsigned long long {
      if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
      if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
      if (t == "double" || t == "float64") return 8;
      return 4;
    };
    bool binary = false, ended = false;
    unsigned long long elementBytes = 0;          // the least bytes the declared elements need
    unsigned long long count = 0, itemBytes = 0;  // the current element's count and least size of one
    const auto closeElement = [&] { elementBytes += count * std::max(itemBytes, binary ? 1ull : 2ull); };
    std::size_t offset = 0;
    for (std::size_t lineNo = 1; offset < head.size() && !ended; ++lineNo) {
      const std::size_t newline = head.find('\n', offset);
      if (newline == std::string::npos) break;
      std::string line = head.substr(offset, newline - offset);
      offset = newline + 1;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const std::string where = "header line " + std::to_string(lineNo);
      for (unsigned char c : line)
        if (c < 0x20 && c != '\t') throw FormatError(path, where, "a control byte in the PLY header");
      std::istringstream words(line);
      std::vector<std::string> w;
      for (std::string word; words >> word;) w.push_back(word);
      if (lineNo == 1) {
        if (w.size() != 1 || w[0] != "ply") throw FormatError(path, where, "a PLY file must start with a line 'ply'");
        continue;
      }
      if (w.empty()) throw FormatError(path, where, "an empty line in the PLY header");
      const std::string& keyword = w[0];
      if (keyword == "comment" || keyword == "obj_info") continue;
      if (keyword == "end_header") {
        if (w.size() != 1) throw FormatError(path, where, "'end_header' takes nothing after it");
        ended = true;
      } else if (keyword == "format") {
        if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
          throw FormatError(path, where, "expected 'format ascii|binary_little_endian|binary_big_endian VERSION'");
        binary = w[1] != "ascii";
      } else if (keyword == "property") {
        const bool list = w.size() == 5 && w[1] == "list";
        if (!(w.size() == 3 && kTypes.count(w[1])) && !(list && kTypes.count(w[2]) && kTypes.count(w[3])))
          throw FormatError(path, where, "expected 'property TYPE NAME' or 'property list TYPE TYPE NAME'");
        if (binary) itemBytes += list ? typeBytes(w[2]) : typeBytes(w[1]);  // a list needs at least its count
      } else if (keyword == "element") {
        if (w.size() != 3) throw FormatError(path, where, "expected 'element NAME COUNT'");
        closeElement();
        itemBytes = 0;
        std::size_t used = 0;
        unsigned long long n = 0;
        try {
          n = std::stoull(w[2], &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != w[2].size() || w[2][0] == '-')
          throw FormatError(path, where, "element '" + w[1] + "' has no valid count");
        if (w[1] == "face" && n > limit.triangles) throw FormatError(path, where, exceeds(n, "faces", limit));
        if (w[1] == "vertex" && n > 3ull * limit.triangles) throw FormatError(path, where, exceeds(n, "vertices", limit));
        count = n;  // ASCII: an item has at least a digit and a newline
      } else {
        // Writers put free text in the header (Blender 2.47: "Created by Blender3D 247 ...",
        // a comment without its keyword); assimp skips it too. Control bytes were refused above.
        if (warnings) warnings->push_back(path + ": " + where + ": unknown PLY header keyword '" + keyword + "', line skipped");
      }
    }
    if (!ended) throw FormatError(path, "header", "a PLY header must end with an end_header line within its first 64 KiB");
    closeElement();
    const unsigned long long body = size - std::min<unsigned long long>(size, offset);
    if (elementBytes > body)
      throw FormatError(path, "header", "truncated PLY: the declared elements need at least " +
                                            std::to_string(elementBytes) + " bytes, the file has " +
                                            std::to_string(body) + " after its header");
  }
}

}  // namespace

std::shared_ptr<ImportChild> makeAssimpChild() { return std::make_shared<ImportChild>(importWithAssimp, memoryForOneMesh()); }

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
  const TriangleLimit limit = triangleLimit(options);
  TriangleMesh mesh;
  if (hasExtension(path, ".off") || hasExtension(path, ".obj")) {
    try {
      mesh = hasExtension(path, ".off") ? readOff(path, limit.triangles) : readObj(path, limit.triangles, options.warnings);
    } catch (const FormatError& e) {
      // Our readers stop at the limit; say which limit it was.
      if (e.problem().find("exceed the limit") == std::string::npos) throw;
      throw FormatError(e.file(), e.where(), e.problem() + " (" + limit.why + ")");
    }
  } else {
    checkDeclaredCounts(path, limit, options.warnings);
    // Assimp reads the whole file into memory first: refuse what cannot be a mesh within the limit.
    std::error_code ec;
    const unsigned long long size = std::filesystem::file_size(path, ec);
    const unsigned long long maxBytes = 256ull * limit.triangles + (1u << 20);
    if (!ec && size > maxBytes)
      throw FormatError(path, "", "a file of " + std::to_string(size) + " bytes exceeds the limit of " +
                                      std::to_string(maxBytes) + " bytes (256 per triangle of " + limit.why + ")");
    // A fresh child's budget also grows with the file: a 200-byte PLY whose face list claims
    // 7.7 billion indices made assimp ask for 31 GB (fuzz finding 9), which half of a large
    // machine's memory would grant.
    const std::size_t budget = std::min<unsigned long long>(memoryForOneMesh(), kImporterBytesBase + kImporterBytesPerFileByte * size);
    mesh = options.assimpChild ? options.assimpChild->import(path, limit.triangles, options.importerSeconds)
                               : ImportChild(importWithAssimp, budget).import(path, limit.triangles, options.importerSeconds);
  }
  if (mesh.triangles.empty()) throw FormatError(path, "", "contains no triangles");
  weldVertices(mesh);
  transformMesh(mesh, options.worldFromMesh);
  for (const Vec3& v : mesh.vertices)
    if (!v.allFinite()) throw FormatError(path, "transform", "produces NaN or infinite coordinates");
  return mesh;
}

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

TriangleMesh importWithAssimp(const std::string& path, std::size_t maxTriangles) {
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

  TriangleMesh mesh;
  mesh.vertices.reserve(vertexCount);
  mesh.triangles.reserve(triangleCount);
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
      if (face.mNumIndices != 3 || !face.mIndices) continue;  // points and lines left after triangulation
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
  return mesh;
}

}  // namespace

}  // namespace overcoat
