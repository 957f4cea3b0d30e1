// `overcoat field MESH_OR_PAINTING [--proxy NAME] --points FILE [--json] [--cached]`: field
// value and gradient at points, sculpt strokes included, exact or (--cached) from the cache.

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cache/field_cache.h"
#include "cli/cli_command.h"
#include "cli/points_file.h"
#include "cli/canvas_source.h"

namespace overcoat::cli {

CommandRegistration registerFieldCommand(CLI::App& parent) {
  struct Options {
    std::string source;
    std::string proxy;
    std::string points;
    bool json = false;
    bool cached = false;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand("field", "Sample the exact canvas field (value and gradient) at points");
  app->add_option("MESH_OR_PAINTING", opt->source, "Proxy mesh file, or a painting (.json)")->required();
  app->add_option("--proxy", opt->proxy, "The painting's proxy to sample (needed when it has several)");
  app->add_option("--points", opt->points, "Text file with one 'x y z' per line (world units)")->required();
  app->add_flag("--json", opt->json, R"(Print {"samples":[{"p":[x,y,z],"value":v,"gradient":[gx,gy,gz]},...]})");
  addQuietFlag(*app, opt->quiet);
  app->add_flag("--cached", opt->cached,
                "Answer from the sparse cache (default voxel and band around level 0; the exact field beyond it)");
  return {app, [opt]() {
            const std::vector<Vec3> points = readPointsFile(opt->points);
            const std::unique_ptr<CanvasSource> source = loadCanvasSource(opt->source, opt->proxy);
            std::vector<FieldSample> samples;
            if (opt->cached)
              FieldCache(*source->field).sampleBatch(points, samples);
            else
              source->field->sampleBatch(points, samples);
            if (opt->json) {
              nlohmann::json list = nlohmann::json::array();
              for (std::size_t i = 0; i < points.size(); ++i) {
                const Vec3& p = points[i];
                const Vec3& g = samples[i].gradient;
                list.push_back({{"p", {p.x(), p.y(), p.z()}}, {"value", samples[i].value}, {"gradient", {g.x(), g.y(), g.z()}}});
              }
              std::cout << nlohmann::json{{"samples", list}}.dump() << "\n";
            } else {
              for (std::size_t i = 0; i < points.size(); ++i) {
                const Vec3& p = points[i];
                const Vec3& g = samples[i].gradient;
                std::printf("%.17g %.17g %.17g  %.17g  %.17g %.17g %.17g\n", p.x(), p.y(), p.z(), samples[i].value,
                            g.x(), g.y(), g.z());
              }
            }
            return 0;
          }};
}

}  // namespace overcoat::cli
