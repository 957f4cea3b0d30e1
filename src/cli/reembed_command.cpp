// `overcoat reembed PAINTING.json -o OUT.json [--proxy NAME] [--file NEW.obj | --transform M
// | --translate X,Y,Z] [--remove-sculpts] [--cached] [--json] [--quiet]`: the non-destructive
// edit. Replaces or moves a proxy, or drops its sculpts, then embeds every stroke again from
// its stored 2D input, and reports the strokes that moved and how far. Nothing is written
// unless the whole re-embed succeeded.

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/cli_command.h"
#include "cli/command_interrupter.h"
#include "cli/painting_reembed.h"
#include "cli/render_flags.h"

namespace overcoat::cli {

CommandRegistration registerReembedCommand(CLI::App& parent) {
  struct Options {
    std::string painting, output, proxy, file, transform, translate;
    bool removeSculpts = false, cached = false, json = false, quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "reembed", "Replace or move a proxy, or drop its sculpts, and embed every stroke again from its 2D input");
  app->add_option("PAINTING", opt->painting, "Painting (JSON, format overcoat-painting)")->required();
  app->add_option("-o,--output", opt->output, "Painting to write")->required();
  app->add_option("--proxy", opt->proxy, "The proxy to change (needed when the painting has several)");
  CLI::Option* file = app->add_option("--file", opt->file, "Replace the proxy's mesh with this file");
  CLI::Option* transform = app->add_option(
      "--transform", opt->transform, "New world-from-mesh transform: 16 comma-separated numbers, column-major");
  CLI::Option* translate =
      app->add_option("--translate", opt->translate, "Move the proxy by X,Y,Z world units (after its transform)");
  transform->excludes(translate);
  app->add_flag("--remove-sculpts", opt->removeSculpts, "Drop every sculpt stroke on the proxy");
  app->add_flag("--cached", opt->cached, "Embed on the sparse cache (default: as the painting was embedded)");
  app->add_flag("--json", opt->json, "Print the moved strokes as JSON");
  addQuietFlag(*app, opt->quiet);
  (void)file;
  return {app, [opt]() {
            ProxyChange change;
            change.proxy = opt->proxy;
            change.file = opt->file;
            change.removeSculpts = opt->removeSculpts;
            change.cached = opt->cached;
            if (!opt->transform.empty()) {
              const std::vector<double> v = parseNumberList(opt->transform, 16, "--transform");
              change.worldFromMesh = Eigen::Map<const Mat4>(v.data());
            }
            if (!opt->translate.empty()) {
              const std::vector<double> v = parseNumberList(opt->translate, 3, "--translate");
              change.translateWorld = Vec3(v[0], v[1], v[2]);
            }

            CommandInterrupter interrupter(opt->quiet);  // Ctrl+C: nothing is written
            Document doc = loadDocument(opt->painting);
            const ReembedOutcome outcome = reembedPainting(doc, change, opt->painting, &interrupter);
            saveDocument(doc, opt->output);

            const nlohmann::json j = reembedOutcomeJson(outcome, opt->output);
            if (opt->json) {
              std::cout << j.dump(1) << "\n";
            } else {
              std::printf("%s: re-embedded %zu actions on '%s'; %zu of %zu strokes moved, the farthest by %.6g world "
                          "units\n",
                          opt->output.c_str(), doc.state().actions.size(), outcome.proxy.c_str(),
                          j["moved"].get<std::size_t>(), outcome.moves.size(), j["largest_move"].get<double>());
              for (const StrokeMove& m : outcome.moves)
                if (m.moved.maxWorld > 1e-9)
                  std::printf("  action %zu piece %zu: max %.6g, median %.6g, mean %.6g%s\n", m.action, m.piece,
                              m.moved.maxWorld, m.moved.medianWorld, m.moved.meanWorld,
                              m.moved.resplit ? " (split differently)" : "");
            }
            return 0;
          }};
}

}  // namespace overcoat::cli
