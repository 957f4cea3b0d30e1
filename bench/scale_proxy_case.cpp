#include "scale_proxy_case.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "bench_meshes.h"
#include "geometry/triangle_closest_point.h"
#include "measured_child.h"

namespace overcoat::bench {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kQueries = 20'000;  // points near the surface, for `overcoat field`
constexpr std::size_t kChecked = 60;      // of them, checked against every triangle
constexpr int kStrokes = 20;

struct ProxyRun {
  std::size_t triangles = 0;
  MeasuredChild import;    // overcoat info
  MeasuredChild setup;     // overcoat field, one point: import and the field's structures
  MeasuredChild queries;   // overcoat field, kQueries points
  MeasuredChild paint;     // overcoat paint, kStrokes strokes seen from above
  double strokeMedianMs = 0.0, strokeMaxMs = 0.0;
  double maxErrorWorld = 0.0;  // |field| against the brute-force distance, kChecked points
};

void writePoints(const std::vector<Vec3>& points, const std::string& path) {
  std::ofstream out(path);
  char line[96];
  for (const Vec3& p : points) {
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    out << line;
  }
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

// Level-set strokes across the torus seen from above, each crossing its tube twice.
void writeScript(const std::string& meshPath, const std::string& path) {
  nlohmann::json actions = nlohmann::json::array();
  for (int i = 0; i < kStrokes; ++i) {
    nlohmann::json points = nlohmann::json::array();
    for (int k = 0; k < 20; ++k) points.push_back({200.0 + 12.0 * k, 150.0 + 10.0 * i, 1.0});
    actions.push_back({{"type", "stroke"}, {"camera", "top"}, {"proxy", "torus"}, {"tool", "level_set"}, {"level", 0.0},
                       {"brush", {{"color", {0.8, 0.2, 0.1, 1.0}}, {"width_px", 4}, {"shape", "round"}}},
                       {"points", points}});
  }
  const nlohmann::json script = {
      {"format", "overcoat-input"},
      {"version", 1},
      {"proxies", {{{"name", "torus"}, {"file", meshPath}}}},
      {"cameras", {{{"name", "top"}, {"eye", {0, 0, 5}}, {"target", {0, 0, 0}}, {"up", {0, 1, 0}},
                    {"projection", "perspective"}, {"fov_y_deg", 40}, {"width", 640}, {"height", 480}}}},
      {"actions", actions}};
  std::ofstream(path) << script.dump();
}

ProxyRun measure(int nu, int nv, const fs::path& folder) {
  ProxyRun run;
  const std::string mesh = (folder / "torus.obj").string(), points = (folder / "points.txt").string(),
                    one = (folder / "one.txt").string(), script = (folder / "script.json").string(),
                    out = (folder / "out.txt").string(), answers = (folder / "answers.json").string();
  std::vector<Vec3> near;
  std::vector<double> bruteDistance;  // of the first kChecked points, over every triangle
  {
    const TriangleMesh torus = bumpyTorus(nu, nv);
    run.triangles = torus.triangles.size();
    writeObjFile(torus, mesh, "the scale proxy");
    near = nearSurfacePoints(torus, 0.05, kQueries, 7);
    for (std::size_t i = 0; i < kChecked; ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& t : torus.triangles)
        best = std::min(best, (closestPointOnTriangle(near[i], torus.vertices[t[0]], torus.vertices[t[1]],
                                                      torus.vertices[t[2]]).point - near[i]).squaredNorm());
      bruteDistance.push_back(std::sqrt(best));
    }
  }
  writePoints(near, points);
  writePoints({near.front()}, one);
  writeScript(mesh, script);

  run.import = runMeasuredCli({"info", mesh}, out, "overcoat info");
  run.setup = runMeasuredCli({"field", mesh, "--points", one, "-q"}, out, "overcoat field");
  run.queries = runMeasuredCli({"field", mesh, "--points", points, "--json", "-q"}, answers, "overcoat field");
  const nlohmann::json samples = nlohmann::json::parse(readTextFile(answers)).at("samples");
  if (samples.size() != near.size())
    throw std::runtime_error("overcoat field answered " + std::to_string(samples.size()) + " of " +
                             std::to_string(near.size()) + " points");
  for (std::size_t i = 0; i < kChecked; ++i)
    run.maxErrorWorld = std::max(run.maxErrorWorld, std::abs(std::abs(samples[i].at("value").get<double>()) - bruteDistance[i]));
  run.paint = runMeasuredCli({"paint", script, "-o", (folder / "painting.json").string(), "--report",
                              (folder / "report.json").string(), "--quiet"},
                             out, "overcoat paint");
  const nlohmann::json report = nlohmann::json::parse(readTextFile((folder / "report.json").string()));
  std::vector<double> ms;
  for (const nlohmann::json& s : report.at("strokes")) ms.push_back(s.at("time_ms").get<double>());
  if (ms.size() < static_cast<std::size_t>(kStrokes))
    throw std::runtime_error("overcoat paint reported " + std::to_string(ms.size()) + " of " + std::to_string(kStrokes) + " strokes");
  std::sort(ms.begin(), ms.end());
  run.strokeMedianMs = ms.empty() ? 0.0 : ms[ms.size() / 2];
  run.strokeMaxMs = ms.empty() ? 0.0 : ms.back();
  return run;
}

nlohmann::json runJson(const ProxyRun& r) {
  return {{"triangles", r.triangles},
          {"import_s", r.import.seconds},
          {"import_peak_rss_bytes", r.import.peakRssBytes},
          {"field_setup_s", r.setup.seconds},
          {"field_queries_s", r.queries.seconds},
          {"field_peak_rss_bytes", r.queries.peakRssBytes},
          {"queries", kQueries},
          {"paint_s", r.paint.seconds},
          {"paint_peak_rss_bytes", r.paint.peakRssBytes},
          {"stroke_median_ms", r.strokeMedianMs},
          {"stroke_max_ms", r.strokeMaxMs},
          {"max_error_world", r.maxErrorWorld}};
}

}  // namespace

BenchResults scaleTwoMillionTrianglesCase(const BenchOptions& options) {
  // bumpyTorus(nu, nv) has 2 nu nv triangles: 1000 x 1000 is 2,000,000.
  const int full = options.quick ? 316 : 1000;
  const fs::path root = fs::temp_directory_path() / ("overcoat-scale-proxy-" + std::to_string(getpid()));
  fs::create_directories(root);
  std::vector<ProxyRun> runs;
  try {
    for (const int n : {static_cast<int>(std::lround(full / std::sqrt(10.0))), full}) {
      const fs::path folder = root / std::to_string(n);
      fs::create_directories(folder);
      runs.push_back(measure(n, n, folder));
      const ProxyRun& r = runs.back();
      std::printf("  %zu triangles: import %.1f s (peak %.0f MB); field ready %.1f s, %zu queries %.1f s (peak %.0f MB); "
                  "paint %d strokes %.1f s (median %.1f ms, max %.1f ms; peak %.0f MB); largest |error| %.2g\n",
                  r.triangles, r.import.seconds, r.import.peakRssBytes / 1e6, r.setup.seconds, kQueries,
                  r.queries.seconds, r.queries.peakRssBytes / 1e6, kStrokes, r.paint.seconds, r.strokeMedianMs,
                  r.strokeMaxMs, r.paint.peakRssBytes / 1e6, r.maxErrorWorld);
      std::fflush(stdout);
    }
  } catch (...) {
    fs::remove_all(root);
    throw;
  }
  fs::remove_all(root);

  const ProxyRun& small = runs.front();
  const ProxyRun& big = runs.back();
  const std::string size = std::to_string(big.triangles) + " triangles";
  const double queryUs = 1e6 * (big.queries.seconds - big.setup.seconds) / kQueries;
  BenchResults results;
  BenchResult import = plainResult("scale.two_million_triangles", big.import.seconds, "s");
  import.extra["measures"] = "overcoat info (read, weld, validate) of " + size + " of OBJ";
  import.extra["runs"] = {runJson(small), runJson(big)};
  results.push_back(import);
  BenchResult setup = plainResult("scale.two_million_triangles.field_setup", big.setup.seconds, "s");
  setup.extra["measures"] = "overcoat field with one point: import, pseudonormals, BVH, winding-number tree";
  results.push_back(setup);
  BenchResult query = plainResult("scale.two_million_triangles.query_us", queryUs, "us");
  query.extra["measures"] = "exact value + gradient per point within 0.05 of the surface, the command's batch on every core ((" + std::to_string(kQueries) +
               "-point run - one-point run) / points)";
  results.push_back(query);
  BenchResult stroke = plainResult("scale.two_million_triangles.paint_stroke_ms", big.strokeMedianMs, "ms");
  stroke.extra["measures"] = "median of " + std::to_string(kStrokes) + " level-set strokes, exact field (overcoat paint --report)";
  stroke.extra["max_ms"] = big.strokeMaxMs;
  stroke.extra["paint_s"] = big.paint.seconds;
  results.push_back(stroke);
  const double peak = std::max({big.import.peakRssBytes, big.queries.peakRssBytes, big.paint.peakRssBytes});
  BenchResult memory = plainResult("scale.two_million_triangles.peak_bytes_per_triangle", peak / big.triangles, "B");
  memory.extra["measures"] = "the largest peak RSS of info, field and paint, per triangle";
  results.push_back(memory);
  BenchResult error = plainResult("scale.two_million_triangles.max_error", big.maxErrorWorld, "world units");
  error.peer = "goal: 1e-9, | |f| - brute-force distance over every triangle |, " + std::to_string(kChecked) + " points";
  error.peerValue = 1e-9;
  results.push_back(error);
  BenchResult growth = plainResult("scale.two_million_triangles.setup_growth",
                                   (big.setup.seconds / big.triangles) / (small.setup.seconds / small.triangles), "ratio");
  growth.peer = "field setup seconds per triangle at " + size + " over at " + std::to_string(small.triangles) +
                " (1: linear; log n from the trees)";
  growth.peerValue = 1.0;
  results.push_back(growth);
  return results;
}

}  // namespace overcoat::bench
