#include "app/app_options.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "render/render_scene.h"
#include "util/error.h"

namespace overcoat::app {
namespace {

constexpr int kMinWindowSidePixels = 64;

void parseSize(const std::string& text, AppOptions& options) {
  static const std::regex pattern(R"((\d{1,6})x(\d{1,6}))");
  std::smatch m;
  if (!std::regex_match(text, m, pattern))
    throw ArgumentError("--size", "must be WIDTHxHEIGHT in pixels (e.g. 1280x800), got '" + text + "'");
  const int w = std::stoi(m[1]), h = std::stoi(m[2]);
  if (w < kMinWindowSidePixels || h < kMinWindowSidePixels || w > kMaxImageSidePixels || h > kMaxImageSidePixels)
    throw ArgumentError("--size", "each side must be in [" + std::to_string(kMinWindowSidePixels) + ", " +
                                      std::to_string(kMaxImageSidePixels) + "] pixels, got '" + text + "'");
  options.widthPixels = w;
  options.heightPixels = h;
}

}  // namespace

std::optional<AppOptions> parseAppOptions(int argc, char** argv, int& exitCode) {
  AppOptions options;
  std::string size;
  CLI::App cli("OverCoat painting app: paint, sculpt and orbit 3D strokes on proxy meshes", "overcoat-app");
  cli.add_option("FILE", options.file, "Painting (.json) or input script to open");
  cli.add_option("--size", size, "Window client area in pixels, WIDTHxHEIGHT (default 1280x800)");
  cli.add_option("--play", options.playPath, "Scripted events (JSON) fed through the normal input path");
  cli.add_option("--screenshot", options.screenshotPath, "Write the window framebuffer (PNG) after the last event");
  cli.add_option("--save", options.savePath, "Save the painting after the last event, then exit");
  cli.add_option("--stats", options.statsPath,
                 "Write frame times and each stroke's release-to-shown time (JSON) when the app exits");
  cli.add_flag("--quit-after-play", options.quitAfterPlay, "Exit once the events have been played");
  try {
    cli.parse(argc, argv);
    if (!size.empty()) parseSize(size, options);
    if (!options.statsPath.empty()) {
      const std::filesystem::path folder = std::filesystem::absolute(options.statsPath).parent_path();
      if (!std::filesystem::is_directory(folder))
        throw ArgumentError("--stats", "the folder " + folder.string() + " does not exist");
      if (std::filesystem::is_directory(options.statsPath))
        throw ArgumentError("--stats", options.statsPath + " is a folder, not a file");
    }
  } catch (const CLI::ParseError& e) {
    exitCode = cli.exit(e);
    return std::nullopt;
  } catch (const Error& e) {
    std::fprintf(stderr, "overcoat-app: %s\n", e.what());
    exitCode = 2;
    return std::nullopt;
  }
  return options;
}

}  // namespace overcoat::app
