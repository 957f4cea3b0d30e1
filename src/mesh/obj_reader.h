#pragma once
// Reader for Wavefront OBJ geometry (v and f records). Our own, because assimp's OBJ
// importer costs milliseconds even for a tiny file and reports problems without a line;
// this one is fast and names the line of every problem. Materials, normals, texture
// coordinates, groups, lines and points are ignored.

#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace overcoat {

// Parses an OBJ file: "v x y z [w]" and "f i[/t][/n] ..." records with 1-based or negative
// (relative) indices; polygons are fan-triangulated. Faces of fewer than three corners,
// lines and points carry no surface: they are dropped, and counted in one warning (naming
// the first line) appended to `warnings` if given. Throws FormatError with the line for
// non-numeric values, NaN/Inf or out-of-range indices.
TriangleMesh readObj(const std::string& path, std::size_t maxTriangles, std::vector<std::string>* warnings = nullptr);

}  // namespace overcoat
