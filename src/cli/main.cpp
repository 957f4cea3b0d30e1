// `overcoat`: the headless command-line front end. A straight line: parse, validate, run,
// report. Library errors become one message on stderr and a non-zero exit.

#include <iostream>
#include <vector>

#include "cli/cli_command.h"
#include "util/error.h"
#include "util/interrupter.h"

int main(int argc, char** argv) {
  using namespace overcoat;
  CLI::App app{"OverCoat-VDB: 3D painting on an implicit canvas (headless tools)", "overcoat"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "overcoat 0.1.0");

  std::vector<cli::CommandRegistration> commands = {
      cli::registerInfoCommand(app),
      cli::registerFieldCommand(app),
      cli::registerCompareCommand(app),
      cli::registerExportFieldCommand(app),
      cli::registerRenderCommand(app),
      cli::registerTurntableCommand(app),
      cli::registerPaintCommand(app),
      cli::registerReembedCommand(app),
      cli::registerExportCommand(app),
      cli::registerStatsCommand(app),
      cli::registerConvertCommand(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (const auto& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const InterruptedError& e) {
    // 128 + SIGINT: the shell's code for a command Ctrl+C ended. Outputs are written whole or
    // not at all, so nothing the command would have replaced was touched.
    std::cerr << "overcoat: " << e.what() << " (Ctrl+C); nothing more was written\n";
    return 130;
  } catch (const Error& e) {
    std::cerr << "overcoat: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "overcoat: unexpected error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
