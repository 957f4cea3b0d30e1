// `overcoat export PAINTING.json --format obj|json-curves|gltf -o FILE [--with-proxies]`:
// stroke centerlines as OBJ polylines or as the curves JSON, or the strokes as ribbon
// meshes in glTF binary (docs/file-format.md). Written atomically: nothing on an error.

#include <iostream>

#include "cli/cli_command.h"
#include "cli/command_interrupter.h"
#include "util/durable_file.h"
#include "paint/curve_export.h"
#include "render/gltf_export.h"
#include "render/render_scene.h"
#include "util/error.h"

namespace overcoat::cli {

CommandRegistration registerExportCommand(CLI::App& parent) {
  struct Options {
    std::string painting, format, output;
    bool quiet = false, withProxies = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "export", "Write stroke centerlines as OBJ polylines or curves JSON, or the strokes as glTF ribbon meshes");
  app->add_option("PAINTING", opt->painting, "Painting (JSON, format overcoat-painting)")->required();
  app->add_option("--format", opt->format,
                  "obj (polylines, one object per stroke), json-curves, or gltf (binary .glb: ribbons on the canvas)")
      ->required()
      ->check(CLI::IsMember({"obj", "json-curves", "gltf"}));
  app->add_option("-o,--output", opt->output, "File to write")->required();
  app->add_flag("--with-proxies", opt->withProxies, "gltf: add the visible proxies' sculpted meshes as hidden nodes");
  addQuietFlag(*app, opt->quiet);
  return {app, [opt]() {
            if (opt->withProxies && opt->format != "gltf")
              throw ArgumentError("--with-proxies", "only the gltf format carries proxies");
            CommandInterrupter interrupter(opt->quiet);  // Ctrl+C: exit 130, nothing written
            const Painting painting = loadPainting(opt->painting, &interrupter);
            if (opt->format == "gltf") {
              // The ribbons lie on the canvas: the proxies' fields give their orientation.
              RenderScene scene = renderSceneFromPainting(painting, opt->painting, /*allowMissingTips=*/true);
              attachPaintingProxies(scene, painting);
              GltfExportOptions options;
              options.withProxies = opt->withProxies;
              const GltfExport glb = paintingToGlb(painting, scene, opt->painting, options, &interrupter);
              writeFileDurably(opt->output, glb.glb);
              if (!opt->quiet)
                std::cout << opt->output << ": " << glb.strokes << " strokes as " << glb.triangles << " triangles in "
                          << glb.strokeNodes << " stroke node(s), " << glb.proxyNodes << " hidden proxy node(s) (gltf, "
                          << glb.glb.size() << " bytes)\n";
              return 0;
            }
            const std::string content = opt->format == "obj" ? strokesToObj(painting, opt->painting)
                                                             : strokesToCurvesJson(painting, opt->painting).dump(1) + "\n";
            writeFileDurably(opt->output, content);
            std::size_t points = 0;
            for (const PaintingStroke& s : painting.strokes) points += s.pointsWorld.size();
            std::cout << opt->output << ": " << painting.strokes.size() << " strokes, " << points << " points ("
                      << opt->format << ")\n";
            return 0;
          }};
}

}  // namespace overcoat::cli
