#include "cli/mesh_inspection.h"

#include "field/sign_method.h"
#include "mesh/mesh_import.h"

namespace overcoat::cli {

InspectedMesh inspectMesh(const std::string& path) {
  std::vector<std::string> importWarnings;
  MeshImportOptions import;
  import.warnings = &importWarnings;
  InspectedMesh out;
  out.mesh = importMesh(path, import);
  out.report = prepareProxyMesh(out.mesh);
  out.report.warnings.insert(out.report.warnings.begin(), importWarnings.begin(), importWarnings.end());
  return out;
}

nlohmann::json meshReportJson(const std::string& file, const MeshReport& r) {
  const SignChoice sign = chooseSignMethod(r);
  return {{"file", file},
          {"vertices", r.vertices},
          {"triangles", r.triangles},
          {"closed", r.closed},
          {"manifold", r.manifold},
          {"oriented", r.oriented},
          {"outward", r.outward},
          {"flipped", r.flipped},
          {"signed_volume", r.signedVolume},
          {"boundary_edges", r.boundaryEdges},
          {"non_manifold_edges", r.nonManifoldEdges},
          {"misoriented_edges", r.misorientedEdges},
          {"degenerate", r.degenerate},
          {"components", r.components},
          {"sign_method", signMethodName(sign.method)},
          {"sign_reason", sign.reason},
          {"bbox", {{r.bbox.lo.x(), r.bbox.lo.y(), r.bbox.lo.z()}, {r.bbox.hi.x(), r.bbox.hi.y(), r.bbox.hi.z()}}},
          {"warnings", r.warnings}};
}

}  // namespace overcoat::cli
