#pragma once
// The command line of overcoat-app:
//   overcoat-app [FILE] [--size WxH] [--play EVENTS.json] [--screenshot OUT.png]
//                [--save OUT.json] [--stats STATS.json] [--quit-after-play]
// FILE is a painting or an input script (replayed into a new document).

#include <optional>
#include <string>

namespace overcoat::app {

struct AppOptions {
  std::string file;              // "" : a new document
  int widthPixels = 1280;        // window client area
  int heightPixels = 800;
  std::string playPath;          // scripted events, fed through the real input path
  std::string screenshotPath;    // the window framebuffer after the last event
  std::string savePath;          // the painting after the last event; then the app exits
  std::string statsPath;         // frame and stroke timings (frame_stats.h), written on exit
  bool quitAfterPlay = false;

  // A scripted run: it ends on its own.
  bool scripted() const { return !playPath.empty() || !savePath.empty() || quitAfterPlay; }
};

// Parses the command line. On --help prints the usage and returns nullopt with exitCode 0;
// on a bad flag prints "overcoat-app: FLAG: problem" and returns nullopt with exitCode 2.
std::optional<AppOptions> parseAppOptions(int argc, char** argv, int& exitCode);

}  // namespace overcoat::app
