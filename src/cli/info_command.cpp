// `overcoat info MESH [--json]`: the proxy mesh validation report.

#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/cli_command.h"
#include "cli/mesh_inspection.h"
#include "field/sign_method.h"

namespace overcoat::cli {
namespace {

void printText(const std::string& file, const MeshReport& r) {
  const SignChoice sign = chooseSignMethod(r);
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
            << "  components    " << r.components << "\n"
            << "  sign          " << signMethodName(sign.method) << ": " << sign.reason << "\n";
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
            const MeshReport report = inspectMesh(opt->mesh).report;
            if (opt->json)
              std::cout << meshReportJson(opt->mesh, report).dump(2) << "\n";
            else
              printText(opt->mesh, report);
            return 0;
          }};
}

}  // namespace overcoat::cli
