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

}  // namespace overcoat::cli
