#pragma once
// Reading a mesh file through assimp: every mesh of the file merged, under its node
// transforms. Meant to run in the importer's child process (import_server.h), since assimp
// can hang or crash on malformed files.

#include <cstddef>
#include <string>

#include "mesh/import_server.h"

namespace overcoat {

// The triangles of `path` (only the readers that claim its extension may read it), with a
// warning counting the points, lines and other faces without three corners it dropped.
// Throws FormatError naming the file when assimp refuses it, when it holds no meshes, has
// more than maxTriangles triangles (or 3 x that + 3 vertices), a NaN or infinite coordinate
// or a vertex index out of range; std::bad_alloc when assimp ran out of memory.
ImportedMesh importWithAssimp(const std::string& path, std::size_t maxTriangles);

}  // namespace overcoat
