// `overcoat info MESH [--json]`: the proxy mesh validation report.

#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/cli_command.h"
#include "mesh/mesh_import.h"
#include "mesh/mesh_validation.h"

namespace overcoat::cli {
namespace {

nlohmann::json reportJson(const std::string& file, const MeshReport& r) {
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
          {"bbox", {{r.bbox.lo.x(), r.bbox.lo.y(), r.bbox.lo.z()}, {r.bbox.hi.x(), r.bbox.hi.y(), r.bbox.hi.z()}}},
          {"warnings", r.warnings}};
}

void printText(const std::string& file, const MeshReport& r) {
  const auto yes = [](bool b) { return b ? "yes" : "no"; };
  std::cout << file << "\n"
            << "  vertices      " << r.vertices << "\n"
            << "  triangles     " << r.triangles << "\n"
            << "  bbox          [" << r.bbox.lo.transpose() << "] .. [" << r.bbox.hi.transpose() << "]\n"
            << "  closed        " << yes(r.closed) << " (" << r.boundaryEdges << " boundary edges)\n"
            << "  manifold      " << yes(r.manifold) << " (" << r.nonManifoldEdges << " non-manifold edges)\n"
            << "  oriented      " << yes(r.oriented) << " (" << r.misorientedEdges << " misoriented edges)\n"
            << "  outward       " << yes(r.outward) << " (signed volume " << r.signedVolume << ")"
            << (r.flipped ? ", flipped on load" : "") << "\n"
            << "  degenerate    " << r.degenerate << "\n"
            << "  components    " << r.components << "\n";
  for (const std::string& w : r.warnings) std::cout << "  warning: " << w << "\n";
}

}  // namespace

CommandRegistration registerInfoCommand(CLI::App& parent) {
  struct Options {
    std::string mesh;
    bool json = false;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand("info", "Print the validation report of a proxy mesh (any format assimp reads)");
  app->add_option("MESH", opt->mesh, "Mesh file: OBJ, FBX, PLY, STL, glTF/GLB, OFF, ...")->required();
  app->add_flag("--json", opt->json, "Print one JSON object instead of text");
  addQuietFlag(*app, opt->quiet);
  return {app, [opt]() {
            std::vector<std::string> importWarnings;
            MeshImportOptions import;
            import.warnings = &importWarnings;
            TriangleMesh mesh = importMesh(opt->mesh, import);
            MeshReport report = prepareProxyMesh(mesh);
            report.warnings.insert(report.warnings.begin(), importWarnings.begin(), importWarnings.end());
            if (opt->json)
              std::cout << reportJson(opt->mesh, report).dump(2) << "\n";
            else
              printText(opt->mesh, report);
            return 0;
          }};
}

}  // namespace overcoat::cli
