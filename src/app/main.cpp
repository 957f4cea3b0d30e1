// overcoat-app: the painting window (docs/app.md). A straight line: parse the options,
// build the app, run its frame loop.

#include <cstdio>
#include <exception>

#include "app/app.h"
#include "app/app_options.h"
#include "app/event_script.h"
#include "util/error.h"

int main(int argc, char** argv) {
  int exitCode = 0;
  const std::optional<overcoat::app::AppOptions> options = overcoat::app::parseAppOptions(argc, argv, exitCode);
  if (!options) return exitCode;
  // A bad event file is a bad flag: reported before any window opens.
  std::vector<overcoat::app::InputEvent> events;
  try {
    if (!options->playPath.empty()) events = overcoat::app::loadEventScript(options->playPath);
  } catch (const overcoat::Error& e) {
    std::fprintf(stderr, "overcoat-app: --play: %s\n", e.what());
    return 2;
  }
  try {
    overcoat::app::App app(*options, std::move(events));
    return app.run();
  } catch (const std::exception& e) {
    // Only what the app cannot show in its window ends up here (no display, no GL 3.3).
    std::fprintf(stderr, "overcoat-app: %s\n", e.what());
    return 1;
  }
}
