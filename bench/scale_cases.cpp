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
  double generateSeconds = 0.0;
  double saveSeconds = 0.0, loadSeconds = 0.0, fileBytes = 0.0;                // JSON text
  double cborSaveSeconds = 0.0, cborLoadSeconds = 0.0, cborFileBytes = 0.0;    // CBOR
  double splats = 0.0, points = 0.0;
  MeasuredChild stats, render;
};

// Loads `path` and checks that it holds all the strokes; seconds.
double timedLoad(const std::string& path, std::size_t strokes) {
  const double t0 = nowSeconds();
  const Painting loaded = loadPainting(path);
  const double seconds = nowSeconds() - t0;
  if (loaded.strokes.size() != strokes)
    throw std::runtime_error(path + " loaded " + std::to_string(loaded.strokes.size()) + " of " +
                             std::to_string(strokes) + " strokes");
  return seconds;
}

ScaleRun measure(std::size_t strokes, const fs::path& folder) {
  ScaleRun run;
  run.strokes = strokes;
  const std::string json = (folder / "painting.json").string(), cbor = (folder / "painting.cbor").string();
  {
    double t0 = nowSeconds();
    const Painting generated = makeScalePainting(strokes, folder.string());
    run.generateSeconds = nowSeconds() - t0;
    t0 = nowSeconds();
    savePainting(generated, json);
    run.saveSeconds = nowSeconds() - t0;
    t0 = nowSeconds();
    savePainting(generated, cbor);
    run.cborSaveSeconds = nowSeconds() - t0;
  }
  run.fileBytes = static_cast<double>(fs::file_size(json));
  run.cborFileBytes = static_cast<double>(fs::file_size(cbor));
  run.loadSeconds = timedLoad(json, strokes);
  fs::remove(json);
  run.cborLoadSeconds = timedLoad(cbor, strokes);
  // As a user runs them, each in its own process: peak memory is the command's own.
  const std::string statsOut = (folder / "stats.json").string();
  run.stats = runMeasuredCli({"stats", cbor, "--json", "--size", "1280x720"}, statsOut, "overcoat stats");
  const nlohmann::json stats = nlohmann::json::parse(readTextFile(statsOut));
  run.splats = stats.at("splats").get<double>();
  run.points = stats.at("points").get<double>();
  run.render = runMeasuredCli({"render", cbor, "-o", (folder / "render.png").string(), "--size", "1280x720", "-q"},
                      (folder / "render.txt").string(), "overcoat render");
  fs::remove(cbor);
  return run;
}

nlohmann::json runJson(const ScaleRun& r) {
  return {{"strokes", r.strokes},
          {"points", r.points},
          {"splats", r.splats},
          {"file_bytes", r.fileBytes},
          {"cbor_file_bytes", r.cborFileBytes},
          {"generate_s", r.generateSeconds},
          {"save_s", r.saveSeconds},
          {"load_s", r.loadSeconds},
          {"cbor_save_s", r.cborSaveSeconds},
          {"cbor_load_s", r.cborLoadSeconds},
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
      std::printf("  %zu strokes, %.0f splats: generate %.1f s; JSON %.0f MB: save %.1f s, load %.1f s; CBOR %.0f MB: "
                  "save %.1f s, load %.1f s; stats %.1f s (peak %.0f MB), render %.1f s (peak %.0f MB)\n",
                  r.strokes, r.splats, r.generateSeconds, r.fileBytes / 1e6, r.saveSeconds, r.loadSeconds,
                  r.cborFileBytes / 1e6, r.cborSaveSeconds, r.cborLoadSeconds, r.stats.seconds,
                  r.stats.peakRssBytes / 1e6, r.render.seconds, r.render.peakRssBytes / 1e6);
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
  load.peer = "goal: 100 MB/s of painting JSON, loading " + size + " of JSON text";
  load.peerValue = 100.0;
  load.extra = {{"runs", {runJson(small), runJson(big)}}};
  results.push_back(load);
  BenchResult save = plainResult("scale.million_strokes.save", big.fileBytes / big.saveSeconds / 1e6, "MB/s");
  save.peer = "goal: 100 MB/s of painting JSON, saving " + size + " as JSON text";
  save.peerValue = 100.0;
  results.push_back(save);
  // The container: the same painting as CBOR, in MB of its JSON text per second (and its own).
  BenchResult cborLoad = plainResult("scale.million_strokes.cbor_load", big.fileBytes / big.cborLoadSeconds / 1e6, "MB/s");
  cborLoad.peer = "goal: 100 MB/s of painting JSON (the same painting's JSON bytes over the CBOR load's time)";
  cborLoad.peerValue = 100.0;
  cborLoad.extra = {{"cbor_mb_per_s", big.cborFileBytes / big.cborLoadSeconds / 1e6}};
  results.push_back(cborLoad);
  BenchResult cborSave = plainResult("scale.million_strokes.cbor_save", big.fileBytes / big.cborSaveSeconds / 1e6, "MB/s");
  cborSave.peer = "goal: 100 MB/s of painting JSON (the same painting's JSON bytes over the CBOR save's time)";
  cborSave.peerValue = 100.0;
  cborSave.extra = {{"cbor_mb_per_s", big.cborFileBytes / big.cborSaveSeconds / 1e6}};
  results.push_back(cborSave);
  results.push_back(plainResult("scale.million_strokes.stats", big.stats.seconds, "s"));
  results.push_back(plainResult("scale.million_strokes.render", big.render.seconds, "s"));
  BenchResult perSplat =
      plainResult("scale.million_strokes.render_peak_per_splat", big.render.peakRssBytes / big.splats, "B/splat");
  perSplat.peer = "goal: 200 bytes per splat, the loaded painting included";
  perSplat.peerValue = 200.0;
  results.push_back(perSplat);
  // Linear growth: the render's peak memory added per splat between the two sizes, over the
  // peak per splat at the full size (above 1: growing faster than the splats).
  const double marginal = (big.render.peakRssBytes - small.render.peakRssBytes) / (big.splats - small.splats);
  BenchResult memoryGrowth =
      plainResult("scale.million_strokes.memory_growth", marginal / (big.render.peakRssBytes / big.splats), "ratio");
  memoryGrowth.peer = "linear: 1 or below (render peak added per splat from " + std::to_string(small.strokes) +
                      " strokes, over the peak per splat)";
  memoryGrowth.peerValue = 1.0;
  memoryGrowth.extra = {{"marginal_bytes_per_splat", marginal}};
  results.push_back(memoryGrowth);
  BenchResult timeGrowth = plainResult("scale.million_strokes.load_growth",
                                       (big.loadSeconds / big.strokes) / (small.loadSeconds / small.strokes), "ratio");
  timeGrowth.peer = "linear: 1 (JSON load seconds per stroke at " + std::to_string(small.strokes) + " strokes)";
  timeGrowth.peerValue = 1.0;
  results.push_back(timeGrowth);
  return results;
}

}  // namespace overcoat::bench
