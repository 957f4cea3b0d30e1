#include "app_cases.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace overcoat::bench {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 1280, kHeight = 720;

// Runs `commandLine` through the shell; throws naming `what` when it fails.
void run(const std::string& commandLine, const std::string& what) {
  const int status = std::system(commandLine.c_str());
  if (status != 0) throw std::runtime_error(what + " failed (" + commandLine + ")");
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// The event script: `strokes` level-set strokes of `points` points, each on a row of its
// own across the bee (window pixels of its first camera at 1280x720; the side panel ends at
// 280), each followed by 30 idle frames as a hand would pause; then an orbit drag of
// `orbitFrames` moves (middle button, one move per frame).
nlohmann::json events(int strokes, int points, int orbitFrames) {
  nlohmann::json ev = nlohmann::json::array();
  ev.push_back({{"type", "tool"}, {"name", "level_set"}, {"level", 0.02}});
  for (int k = 0; k < strokes; ++k) {
    const int y = 250 + 11 * k, x0 = 520;
    ev.push_back({{"type", "down"}, {"button", "left"}, {"x", x0}, {"y", y}});
    for (int i = 1; i + 1 < points; ++i) ev.push_back({{"type", "move"}, {"x", x0 + 8 * i}, {"y", y + i % 3}});
    ev.push_back({{"type", "up"}, {"button", "left"}, {"x", x0 + 8 * (points - 1)}, {"y", y}});
    ev.push_back({{"type", "wait"}, {"frames", 30}});
  }
  ev.push_back({{"type", "down"}, {"button", "middle"}, {"x", 900}, {"y", 400}});
  for (int i = 1; i <= orbitFrames; ++i) ev.push_back({{"type", "move"}, {"x", 900 + 4 * i}, {"y", 400}});
  ev.push_back({{"type", "up"}, {"button", "middle"}, {"x", 900 + 4 * orbitFrames}, {"y", 400}});
  return {{"events", ev}};
}

// A --stats summary ({"median", "p95", "max", "count"}) as the runner prints it; the
// fastest is not in it, so min is the median.
RepeatStats statsOf(const nlohmann::json& summary) {
  return {summary.at("median").get<double>(), summary.at("median").get<double>(), summary.at("max").get<double>(),
          summary.at("count").get<int>()};
}

// The case's scratch folder, removed when the case ends, however it ends.
struct ScratchFolder {
  fs::path path;
  explicit ScratchFolder(fs::path p) : path(std::move(p)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

BenchResults appDensePaintingCase(const BenchOptions& options) {
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0)
    throw std::runtime_error("app.dense_painting runs the app under Xvfb: install xvfb (xvfb-run)");
  const ScratchFolder scratch(fs::temp_directory_path() / ("overcoat_bench_app_" + std::to_string(::getpid())));
  const fs::path& dir = scratch.path;
  const std::string painting = (dir / "creature.json").string();
  const std::string input = std::string(OVERCOAT_DATA_DIR) + "/demos/creature/input.json";
  run(quoted(OVERCOAT_CLI) + " paint " + quoted(input) + " -o " + quoted(painting) + " -q", "painting the demo");

  // The renderer alone, as `overcoat render` draws the painting at the window's size: its
  // wall time (start, load, context, one frame, PNG) is the opening's peer.
  const std::string size = std::to_string(kWidth) + "x" + std::to_string(kHeight);
  const double r0 = nowSeconds();
  run(quoted(OVERCOAT_CLI) + " render " + quoted(painting) + " --size " + size + " -o " + quoted((dir / "render.png").string()) +
          " -q",
      "overcoat render");
  const double renderWallMs = 1e3 * (nowSeconds() - r0);

  const int strokes = options.quick ? 3 : 20, points = 30, orbitFrames = options.quick ? 10 : 60;
  const std::string eventsPath = (dir / "events.json").string(), statsPath = (dir / "stats.json").string();
  std::ofstream(eventsPath) << events(strokes, points, orbitFrames).dump() << "\n";
  // The state folder is the run's own (no recovery offers or recent files from elsewhere),
  // and no autosave falls inside the measured frames.
  const std::string env = "OVERCOAT_APP_STATE_DIR=" + quoted((dir / "state").string()) +
                          " OVERCOAT_APP_AUTOSAVE_SECONDS=1000000 ";
  const std::string log = (dir / "app.log").string();
  try {
    run(env + "xvfb-run -a -s '-screen 0 1400x900x24' " + quoted(OVERCOAT_APP) + " " + quoted(painting) + " --size " +
            size + " --play " + quoted(eventsPath) + " --stats " + quoted(statsPath) + " --quit-after-play >" +
            quoted(log) + " 2>&1",
        "overcoat-app");
  } catch (const std::runtime_error& e) {
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    throw std::runtime_error(std::string(e.what()) + "; its output:\n" + text.substr(text.size() > 2000 ? text.size() - 2000 : 0));
  }
  nlohmann::json stats;
  std::ifstream(statsPath) >> stats;

  std::vector<double> shown, embedded;
  for (const nlohmann::json& s : stats.at("strokes")) {
    shown.push_back(s.at("release_to_shown_ms").get<double>());
    embedded.push_back(s.at("release_to_embedded_ms").get<double>());
  }
  if (shown.size() != static_cast<std::size_t>(strokes))
    throw std::runtime_error("the app showed " + std::to_string(shown.size()) + " of " + std::to_string(strokes) +
                             " strokes");
  const auto summary = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return RepeatStats{v[v.size() / 2], v.front(), v.back(), static_cast<int>(v.size())};
  };
  const RepeatStats shownSummary = summary(shown), embedSummary = summary(embedded);
  const double viewFrameMs = stats.at("view_frame_ms").at("median").get<double>();
  const double renderMs = stats.at("render_ms").at("median").get<double>();
  const nlohmann::json& parts = stats.at("renderer_ms");
  // The CPU's part of a frame: generation, sort and (tile compositor) binning, which the
  // draw time includes.
  const double genSortMs =
      parts.at("generate").get<double>() + parts.at("sort").get<double>() + parts.at("bin").get<double>();
  const std::size_t splats = stats.at("splats").get<std::size_t>();

  BenchResults out;
  BenchResult total = timedResult("app.dense_painting", shownSummary, "ms", 1);
  total.peer = "goal: 100 ms + one view frame of this run";
  total.peerValue = 100.0 + viewFrameMs;
  total.extra = {{"splats", splats},
                 {"strokes", strokes},
                 {"points_per_stroke", points},
                 {"release_to_embedded_ms", embedSummary.median},
                 {"scene_update_ms", stats.at("scene_update_ms").at("median")},
                 {"image", size},
                 {"what", "release to the first frame that shows the embedded stroke, median over the strokes"}};
  out.push_back(total);

  BenchResult orbit = timedResult("app.dense_painting.view_frame", statsOf(stats.at("view_frame_ms")), "ms", 1);
  orbit.peer = "the renderer's own time for the same frames (generate + sort + draw + overlay + readback)";
  orbit.peerValue = renderMs;
  orbit.extra = {{"gen_sort_share", viewFrameMs > 0 ? genSortMs / viewFrameMs : 0.0},
                 {"generate_ms", parts.at("generate")},
                 {"sort_ms", parts.at("sort")},
                 {"draw_ms", parts.at("draw")},
                 {"bin_ms", parts.at("bin")},
                 {"overlay_ms", parts.at("overlay")},
                 {"readback_ms", parts.at("readback")},
                 {"orbit_frames", orbitFrames},
                 {"goal", "ratio <= 1.2; gen_sort_share <= 0.2"}};
  out.push_back(orbit);

  BenchResult open = plainResult("app.dense_painting.open", stats.at("open_ms").get<double>(), "ms");
  open.peer = "overcoat render of the same painting at the same size (wall time)";
  open.peerValue = renderWallMs;
  open.extra = {{"goal", "ratio <= 1.5"}};
  out.push_back(open);

  BenchResult frames = timedResult("app.dense_painting.frame", statsOf(stats.at("frame_ms")), "ms", 1);
  frames.extra = {{"p95_ms", stats.at("frame_ms").at("p95")}, {"frames", stats.at("frame_ms").at("count")}};
  out.push_back(frames);
  return out;
}

}  // namespace overcoat::bench
