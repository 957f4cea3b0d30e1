// `overcoat convert PAINTING -o OUT [-q]`: the same painting as JSON text or CBOR, by the
// output's name (OUT ending in .cbor: CBOR). Reads either, validated as every command
// reads a painting; the output appears only when complete.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/cli_command.h"
#include "paint/painting.h"
#include "util/error.h"

namespace overcoat::cli {

CommandRegistration registerConvertCommand(CLI::App& parent) {
  struct Options {
    std::string painting, output;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(
      "convert", "Write a painting as JSON text or CBOR (by the output's extension: .cbor is CBOR)");
  app->add_option("PAINTING", opt->painting, "Painting (JSON text or CBOR)")->required();
  app->add_option("-o,--output", opt->output, "Output painting (.cbor: CBOR; any other name: JSON text)")->required();
  addQuietFlag(*app, opt->quiet);
  return {app, [opt]() {
            std::error_code ec;
            if (std::filesystem::equivalent(opt->painting, opt->output, ec))
              throw ArgumentError("--output", "is the painting itself; write the conversion to another file");
            const Painting painting = loadPainting(opt->painting);
            savePainting(painting, opt->output);
            if (!opt->quiet)
              std::printf("%s: %zu strokes, %zu sculpts, as %s\n", opt->output.c_str(), painting.strokes.size(),
                          painting.sculpts.size(),
                          documentEncodingFor(opt->output) == DocumentEncoding::Cbor ? "CBOR" : "JSON text");
            return 0;
          }};
}

}  // namespace overcoat::cli
