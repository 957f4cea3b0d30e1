#pragma once
// One `overcoat` sub-command: registers its flags on the CLI11 app and runs when chosen.
// Commands are siblings: each lives in its own file and knows nothing of the others.

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <vector>

namespace overcoat::cli {

// A registered command's action; returns the process exit code.
using CommandAction = std::function<int()>;

struct CommandRegistration {
  CLI::App* app;
  CommandAction run;
};

CommandRegistration registerInfoCommand(CLI::App& parent);
CommandRegistration registerFieldCommand(CLI::App& parent);
CommandRegistration registerCompareCommand(CLI::App& parent);
CommandRegistration registerExportFieldCommand(CLI::App& parent);
CommandRegistration registerRenderCommand(CLI::App& parent);
CommandRegistration registerTurntableCommand(CLI::App& parent);
CommandRegistration registerPaintCommand(CLI::App& parent);
CommandRegistration registerReembedCommand(CLI::App& parent);
CommandRegistration registerExportCommand(CLI::App& parent);
CommandRegistration registerStatsCommand(CLI::App& parent);
CommandRegistration registerConvertCommand(CLI::App& parent);

// --quiet: no progress bar (there is none anyway when stderr is not a terminal).
inline void addQuietFlag(CLI::App& app, bool& quiet) {
  app.add_flag("-q,--quiet", quiet, "No progress bar (none is shown when stderr is not a terminal either)");
}

}  // namespace overcoat::cli
