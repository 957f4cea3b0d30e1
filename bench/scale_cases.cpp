#include "scale_cases.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "bench_timer.h"
#include "measured_child.h"
#include "scale_painting.h"

namespace overcoat::bench {
namespace {

namespace fs = std::filesystem;

struct ScaleRun {
  std::size_t strokes = 0;
  double generateSeconds = 0.0, saveSeconds = 0.0, loadSeconds = 0.0, fileBytes = 0.0;
  double splats = 0.0, points = 0.0;
  MeasuredChild stats, render;
};

std::string readText(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

MeasuredChild runCli(const std::vector<std::string>& args, const std::string& stdoutPath, const std::string& what) {
  std::vector<std::string> argv = {OVERCOAT_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  const MeasuredChild child = runMeasuredChild(argv, stdoutPath);
  if (child.exitCode != 0)
    throw std::runtime_error(what + " exited " + std::to_string(child.exitCode) + " (" + readText(stdoutPath) + ")");
  return child;
}

ScaleRun measure(std::size_t strokes, const fs::path& folder) {
  ScaleRun run;
  run.strokes = strokes;
  const std::string painting = (folder / "painting.json").string();
  {
    double t0 = nowSeconds();
    const Painting generated = makeScalePainting(strokes, folder.string());
    run.generateSeconds = nowSeconds() - t0;
    t0 = nowSeconds();
    savePainting(generated, painting);
    run.saveSeconds = nowSeconds() - t0;
  }
  run.fileBytes = static_cast<double>(fs::file_size(painting));
  {
    const double t0 = nowSeconds();
    const Painting loaded = loadPainting(painting);
    run.loadSeconds = nowSeconds() - t0;
    if (loaded.strokes.size() != strokes)
      throw std::runtime_error("the scale painting loaded " + std::to_string(loaded.strokes.size()) + " of " +
                               std::to_string(strokes) + " strokes");
  }
  const std::string statsOut = (folder / "stats.json").string();
  run.stats = runCli({"stats", painting, "--json", "--size", "1280x720"}, statsOut, "overcoat stats");
  const nlohmann::json stats = nlohmann::json::parse(readText(statsOut));
  run.splats = stats.at("splats").get<double>();
  run.points = stats.at("points").get<double>();
  run.render = runCli({"render", painting, "-o", (folder / "render.png").string(), "--size", "1280x720", "-q"},
                      (folder / "render.txt").string(), "overcoat render");
  fs::remove(painting);
  return run;
}

nlohmann::json runJson(const ScaleRun& r) {
  return {{"strokes", r.strokes},
          {"points", r.points},
          {"splats", r.splats},
          {"file_bytes", r.fileBytes},
          {"generate_s", r.generateSeconds},
          {"save_s", r.saveSeconds},
          {"load_s", r.loadSeconds},
          {"stats_s", r.stats.seconds},
          {"stats_peak_rss_bytes", r.stats.peakRssBytes},
          {"render_s", r.render.seconds},
          {"render_peak_rss_bytes", r.render.peakRssBytes}};
}

}  // namespace

BenchResults scaleMillionStrokesCase(const BenchOptions& options) {
  const std::size_t full = options.quick ? 20'000 : 1'000'000;
  const fs::path root = fs::temp_directory_path() / ("overcoat-scale-" + std::to_string(getpid()));
  fs::create_directories(root);
  std::vector<ScaleRun> runs;
  try {
    for (const std::size_t strokes : {full / 10, full}) {
      const fs::path folder = root / std::to_string(strokes);
      fs::create_directories(folder);
      runs.push_back(measure(strokes, folder));
      const ScaleRun& r = runs.back();
      std::printf("  %zu strokes, %.0f splats, %.0f MB: generate %.1f s, save %.1f s, load %.1f s, stats %.1f s "
                  "(peak %.0f MB), render %.1f s (peak %.0f MB)\n",
                  r.strokes, r.splats, r.fileBytes / 1e6, r.generateSeconds, r.saveSeconds, r.loadSeconds,
                  r.stats.seconds, r.stats.peakRssBytes / 1e6, r.render.seconds, r.render.peakRssBytes / 1e6);
      std::fflush(stdout);
    }
  } catch (...) {
    fs::remove_all(root);
    throw;
  }
  fs::remove_all(root);

  const ScaleRun& small = runs.front();
  const ScaleRun& big = runs.back();
  const std::string size = std::to_string(big.strokes) + " strokes";
  BenchResults results;
  BenchResult load = plainResult("scale.million_strokes", big.fileBytes / big.loadSeconds / 1e6, "MB/s");
  load.peer = "goal: 100 MB/s of painting JSON, loading " + size;
  load.peerValue = 100.0;
  load.extra = {{"runs", {runJson(small), runJson(big)}}};
  results.push_back(load);
  BenchResult save = plainResult("scale.million_strokes.save", big.fileBytes / big.saveSeconds / 1e6, "MB/s");
  save.peer = "goal: 100 MB/s of painting JSON, saving " + size;
  save.peerValue = 100.0;
  results.push_back(save);
  results.push_back(plainResult("scale.million_strokes.stats", big.stats.seconds, "s"));
  results.push_back(plainResult("scale.million_strokes.render", big.render.seconds, "s"));
  BenchResult perSplat =
      plainResult("scale.million_strokes.render_peak_per_splat", big.render.peakRssBytes / big.splats, "B/splat");
  perSplat.peer = "goal: 200 bytes per splat, the loaded painting included";
  perSplat.peerValue = 200.0;
  results.push_back(perSplat);
  // Linear growth: the peak per splat and the load time per stroke at the full size over a tenth of it.
  BenchResult memoryGrowth = plainResult("scale.million_strokes.memory_growth",
                                         (big.render.peakRssBytes / big.splats) / (small.render.peakRssBytes / small.splats),
                                         "ratio");
  memoryGrowth.peer = "linear: render peak per splat at " + std::to_string(small.strokes) + " strokes";
  memoryGrowth.peerValue = 1.0;
  results.push_back(memoryGrowth);
  BenchResult timeGrowth = plainResult("scale.million_strokes.load_growth",
                                       (big.loadSeconds / big.strokes) / (small.loadSeconds / small.strokes), "ratio");
  timeGrowth.peer = "linear: load seconds per stroke at " + std::to_string(small.strokes) + " strokes";
  timeGrowth.peerValue = 1.0;
  results.push_back(timeGrowth);
  return results;
}

}  // namespace overcoat::bench
