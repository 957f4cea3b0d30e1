#pragma once
// Proxy mesh import: OBJ and OFF through our own readers (fast, line-numbered errors), FBX,
// PLY, STL, glTF/GLB and whatever else assimp reads through assimp, in a child process with
// time and memory limits (assimp can hang or crash on malformed files). All meshes of the file
// are merged with their node transforms applied, coincident vertices welded, then the
// proxy's own transform applied.

#include <memory>
#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace overcoat {

class ImportChild;

struct MeshImportOptions {
  Mat4 worldFromMesh = Mat4::Identity();  // the proxy's transform, column-major
  // Refuse files whose triangle count exceeds this, before allocating for them
  // (a mesh too large for memory gets a message, not an out-of-memory kill). Lowered to
  // what half this process's memory holds (physical, ulimit -v, ulimit -d) at ~512 bytes
  // per triangle. Vertices are limited to 3 x this + 3.
  std::size_t maxTriangles = 20'000'000;
  // Formats read through assimp are imported in a child process (child_process_import.h):
  // past this wall-clock time it is killed and the file refused. What it may add to its
  // memory is the same half of this process's memory, or 256 MiB + 512 bytes per byte of
  // the file if that is less.
  double importerSeconds = 120.0;
  // The child process assimp runs in: null, a fresh one per file; else this long-lived one
  // (makeAssimpChild), for callers that import many files.
  std::shared_ptr<ImportChild> assimpChild;
  // Where what was read past goes (a PLY header line no specification knows), one line per
  // finding naming the file and the place; null: nowhere.
  std::vector<std::string>* warnings = nullptr;
};

// A long-lived child process for the assimp formats (child_process_import.h), started on
// the first import, its memory capped once, at half of this process's memory (it cannot
// follow each file's size as a fresh child's budget does).
std::shared_ptr<ImportChild> makeAssimpChild();

// Reads a mesh file. Throws IoError (missing, a directory, unreadable) or FormatError
// (malformed, no triangles, NaN/Inf coordinates, too large), naming the file.
TriangleMesh importMesh(const std::string& path, const MeshImportOptions& options = {});

// Merges vertices with bit-identical coordinates and drops the unused ones. Returns the
// number of vertices removed. Triangle winding is kept.
std::size_t weldVertices(TriangleMesh& mesh);

}  // namespace overcoat
