// `overcoat export PAINTING.json --format obj|json-curves -o FILE`: stroke centerlines as
// OBJ polylines or as the curves JSON (docs/file-format.md). Written atomically.

#include <iostream>

#include "cli/cli_command.h"
#include "util/durable_file.h"
#include "paint/curve_export.h"
#include "util/error.h"

namespace overcoat::cli {

CommandRegistration registerExportCommand(CLI::App& parent) {
  struct Options {
    std::string painting, format, output;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand("export", "Write stroke centerlines as OBJ polylines or curves JSON");
  app->add_option("PAINTING", opt->painting, "Painting (JSON, format overcoat-painting)")->required();
  app->add_option("--format", opt->format, "obj (polylines, one object per stroke) or json-curves")
      ->required()
      ->check(CLI::IsMember({"obj", "json-curves"}));
  app->add_option("-o,--output", opt->output, "File to write")->required();
  addQuietFlag(*app, opt->quiet);
  return {app, [opt]() {
            const Painting painting = loadPainting(opt->painting);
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
