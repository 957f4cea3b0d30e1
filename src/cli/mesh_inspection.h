#pragma once
// A proxy mesh file as `overcoat info` reports it: imported, validated and oriented, with the
// importer's warnings first. The Python module's Mesh.load gives the same report.

#include <nlohmann/json.hpp>
#include <string>

#include "mesh/mesh_validation.h"
#include "mesh/triangle_mesh.h"

namespace overcoat::cli {

struct InspectedMesh {
  TriangleMesh mesh;  // prepared (prepareProxyMesh): outward, as a proxy is used
  MeshReport report;  // the importer's warnings, then the validation's
};

// Imports `path` (any format the importer reads) and validates it. Throws the loaders'
// IoError / FormatError.
InspectedMesh inspectMesh(const std::string& path);

// The report as `overcoat info --json` prints it, `file` as given.
nlohmann::json meshReportJson(const std::string& file, const MeshReport& report);

}  // namespace overcoat::cli
