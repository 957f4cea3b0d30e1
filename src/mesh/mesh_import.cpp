#include "mesh/mesh_import.h"

#include <dlfcn.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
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
#include "util/file_extension.h"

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

bool hasExtension(const std::string& path, const std::string& ext) { return lowerExtension(path) == ext; }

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

// The helper executable the assimp formats are read in: OVERCOAT_IMPORT_HELPER if set; else
// `overcoat-import` beside the program or shared library this code is linked into (an
// installed Python module, a copied program); else the one this build made.
ImportHelper assimpHelper() {
  const char* chosen = std::getenv("OVERCOAT_IMPORT_HELPER");
  if (chosen && *chosen) return ImportHelper{chosen};
  Dl_info self{};
  if (::dladdr(reinterpret_cast<void*>(&assimpHelper), &self) != 0 && self.dli_fname && *self.dli_fname) {
    std::error_code ec;
    const std::filesystem::path beside =
        std::filesystem::weakly_canonical(self.dli_fname, ec).parent_path() / "overcoat-import";
    if (!ec && ::access(beside.c_str(), X_OK) == 0) return ImportHelper{beside.string()};
  }
  return ImportHelper{OVERCOAT_IMPORT_HELPER_PATH};
}

}  // namespace

std::shared_ptr<ImportChild> makeAssimpChild() { return std::make_shared<ImportChild>(assimpHelper(), memoryForOneMesh()); }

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
    mesh = options.assimpChild
               ? options.assimpChild->import(path, limit.triangles, options.importerSeconds, options.warnings)
               : ImportChild(assimpHelper(), budget).import(path, limit.triangles, options.importerSeconds, options.warnings);
  }
  if (mesh.triangles.empty()) throw FormatError(path, "", "contains no triangles");
  weldVertices(mesh);
  transformMesh(mesh, options.worldFromMesh);
  for (const Vec3& v : mesh.vertices)
    if (!v.allFinite()) throw FormatError(path, "transform", "produces NaN or infinite coordinates");
  return mesh;
}

}  // namespace overcoat
