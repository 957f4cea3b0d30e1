// `overcoat paint INPUT.json -o PAINTING.json [--exact | --cached [--prefill]]
// [--report REPORT.json] [--quiet]`: replays an input script, or the input a painting was
// made from, and writes the painting (and the report). Nothing is written unless the whole replay succeeded; both
// files are written atomically.

#include <filesystem>
#include <iostream>
#include <optional>

#include "cli/cli_command.h"
#include "cli/command_interrupter.h"
#include "cli/script_source.h"
#include "paint/script_replay.h"
#include "util/durable_file.h"

namespace overcoat::cli {

CommandRegistration registerPaintCommand(CLI::App& parent) {
  struct Options {
    std::string input;
    std::string output;
    std::string report;
    bool exact = false;
    bool cached = false;
    bool prefill = false;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand("paint", "Replay an input script (overcoat-input v1) into a painting");
  app->add_option("INPUT", opt->input,
                  "Input script (JSON, format overcoat-input, version 1), or a painting whose input to replay")
      ->required();
  app->add_option("-o,--output", opt->output, "Painting to write (JSON, format overcoat-painting, version 3)")
      ->required();
  CLI::Option* exact = app->add_flag("--exact", opt->exact, "Embed on the exact field (the default)");
  CLI::Option* cached =
      app->add_flag("--cached", opt->cached, "Embed on the sparse cache, cross-checked against the exact field");
  exact->excludes(cached);
  app->add_flag("--prefill", opt->prefill,
                "--cached: fill the bands ahead of need on an idle core (the same painting, bit for bit; "
                "see docs/cache.md)")
      ->needs(cached);
  app->add_option("--report", opt->report, "Per-stroke report to write (JSON): iterations, energies, fallbacks, "
                                           "splits, cache errors and polishes");
  addQuietFlag(*app, opt->quiet);
  return {app, [opt]() {
            // From the start, so Ctrl+C while the script loads also stops the replay cleanly,
            // between actions; nothing is written then.
            CommandInterrupter interrupter(opt->quiet);
            const InputScript script = loadScriptOrPaintingInput(opt->input);
            ReplayOptions options;
            options.mode = opt->cached ? FieldMode::Cached : FieldMode::Exact;
            options.prefillBands = opt->prefill;
            const ReplayResult result = replayInputScript(script, options, &interrupter);

            // Both files are complete before either replaces anything.
            DurableFile painting(opt->output);
            std::optional<DurableFile> report;
            const std::string folder = std::filesystem::path(opt->output).parent_path().string();
            writePainting(result.painting, folder.empty() ? "." : folder, painting, documentEncodingFor(opt->output));
            if (!opt->report.empty()) {
              report.emplace(opt->report);
              report->write(paintReportToJson(result.report).dump(1) + "\n");
            }
            painting.commit();
            if (report) report->commit();

            std::size_t fallbacks = 0, polished = 0;
            for (const StrokeReport& s : result.report.strokes) {
              fallbacks += s.fallbacks.size();
              polished += s.polished ? 1 : 0;
            }
            std::cout << opt->output << ": " << result.painting.strokes.size() << " strokes, "
                      << result.painting.sculpts.size() << " sculpts from " << script.actions.size()
                      << " actions (" << result.report.mode << ", " << fallbacks << " fallback points, " << polished
                      << " polished) in " << result.report.milliseconds << " ms\n";
            return 0;
          }};
}

}  // namespace overcoat::cli
