#pragma once
// Reader for the OFF text format (Geomview). Our own, because assimp's OFF importer
// silently accepts out-of-range vertex indices; this one names the line of every problem.

#include <string>

#include "mesh/triangle_mesh.h"

namespace overcoat {

// Parses an OFF file (optionally "COFF"/"NOFF"/"CNOFF"; extra per-vertex and per-face values
// are ignored; polygons are fan-triangulated). Throws FormatError with the line number for
// a bad header, missing or non-numeric values, NaN/Inf, or out-of-range indices.
TriangleMesh readOff(const std::string& path, std::size_t maxTriangles);

}  // namespace overcoat
