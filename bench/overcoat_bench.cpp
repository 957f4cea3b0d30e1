// overcoat-bench: every benchmark case of issue 8 in one runner, peers measured in the same
// run. Prints a table; --json writes {"machine": {...}, "results": [...]}. Asserts nothing.
//
//   overcoat-bench [--quick] [--json OUT.json] [--only NAME] [--backend auto|osmesa|egl] [--diameter PX]
//   overcoat-bench --write-session DIR [--sculpts N] [--strokes M]
//   overcoat-bench --write-scale-painting DIR [--strokes M]
//
// --only runs the cases whose name is NAME or starts with it ("field", "render.table1").

#include <CLI/CLI.hpp>
#include <tbb/info.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "bench_result.h"
#include "cache_cases.h"
#include "embed_cases.h"
#include "field_cases.h"
#include "app_cases.h"
#include "heavy_sculpt_session.h"
#include "machine_info.h"
#include "measured_child.h"
#include "quality_cases.h"
#include "render_cases.h"
#include "render_popping_case.h"
#include "scale_cases.h"
#include "scale_proxy_case.h"
#include "scale_painting.h"
#include "session_cases.h"

using namespace overcoat::bench;

namespace {

// One runnable unit: the case names it produces (the render cases share one measurement).
struct CaseEntry {
  std::vector<std::string> names;
  std::function<BenchResults(const BenchOptions&)> run;
};

std::vector<CaseEntry> allCases() {
  return {
      {{"field.exact_query"}, fieldExactQueryCase},
      {{"field.sculpt_scaling"}, fieldSculptScalingCase},
      {{"cache.sample"}, cacheSampleCase},
      {{"cache.lazy_vs_eager"}, cacheLazyVsEagerCase},
      {{"cache.sculpt_update"}, cacheSculptUpdateCase},
      {{"embed.level_set"}, embedLevelSetCase},
      {{"embed.hair"}, embedHairCase},
      {{"embed.feather"}, embedFeatherCase},
      {{"render.table1", "render.fill_baseline"}, renderCases},
      {{"render.popping"}, renderPoppingCase},
      {{"quality.silhouette"}, qualitySilhouetteCase},
      {{"session.heavy_sculpt"}, sessionHeavySculptCase},
      {{"app.dense_painting"}, appDensePaintingCase},
      {{"scale.million_strokes"}, scaleMillionStrokesCase},
      {{"scale.two_million_triangles"}, scaleTwoMillionTrianglesCase},
  };
}

// The case a result belongs to: its name up to the second dot ("field.exact_query.near").
std::string caseOf(const std::string& resultName) {
  const auto first = resultName.find('.');
  const auto second = first == std::string::npos ? first : resultName.find('.', first + 1);
  return resultName.substr(0, second);
}

// --only NAME selects the cases whose name starts with NAME (all cases when empty).
bool selects(const std::string& only, const std::string& caseName) { return caseName.rfind(only, 0) == 0; }

nlohmann::json numberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json toJson(const BenchResult& r) {
  nlohmann::json j = {{"name", r.name},
                      {"value", numberOrNull(r.value)},
                      {"unit", r.unit},
                      {"peer", r.peer.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.peer)},
                      {"peer_value", numberOrNull(r.peerValue)},
                      {"ratio", numberOrNull(r.ratio())},
                      {"threads", r.threads}};
  if (r.timed) {
    j["median"] = numberOrNull(r.stats.median);
    j["min"] = numberOrNull(r.stats.min);
    j["max"] = numberOrNull(r.stats.max);
    j["reps"] = r.stats.repetitions;
  }
  for (const auto& [key, value] : r.extra.items()) j[key] = value;
  return j;
}

// Writes `text` to path through a temporary file and a rename. Returns false on failure.
bool writeAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out || !(out << text) || !out.flush()) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::filesystem::remove(tmp, ec);
  return !ec;
}

}  // namespace

int main(int argc, char** argv) {
  // A launcher of a measured child (measured_child.h) does that and nothing else.
  if (argc >= 2 && std::strcmp(argv[1], overcoat::bench::kMeasuredLauncherFlag) == 0)
    return overcoat::bench::runAsMeasuredLauncher(argc, argv);
  CLI::App app{"overcoat-bench: the OverCoat-VDB benchmark cases, peers side by side"};
  BenchOptions options;
  std::string jsonPath, only;
  app.add_flag("--quick", options.quick, "smoke-test sizes (finishes within 2 minutes; figures not representative)");
  app.add_option("--json", jsonPath, "write the machine and every result to this JSON file");
  app.add_option("--only", only, "run only the cases whose name is NAME or starts with it");
  app.add_option("--backend", options.glBackend, "render cases: GL backend")
      ->check(CLI::IsMember({"auto", "osmesa", "egl"}));
  app.add_option("--diameter", options.brushDiameterPixels, "render cases: mean brush diameter at paint time, pixels")
      ->check(CLI::Range(0.5, 256.0));
  std::string sessionFolder;
  SessionShape session;
  app.add_option("--write-session", sessionFolder,
                 "write the session.heavy_sculpt script (session.json, session_proxy.obj) into this folder and exit");
  app.add_option("--sculpts", session.sculpts, "--write-session: sculpt strokes")->check(CLI::Range(0, 100000));
  std::string scaleFolder;
  app.add_option("--write-scale-painting", scaleFolder,
                 "write the scale.million_strokes painting of --strokes strokes (painting.cbor, scale_proxy.obj; "
                 "`overcoat convert` gives its JSON text) into this folder and exit");
  app.add_option("--strokes", session.strokes, "--write-session, --write-scale-painting: paint strokes")
      ->check(CLI::Range(0, 10000000));
  CLI11_PARSE(app, argc, argv);

  if (!scaleFolder.empty()) {
    if (!std::filesystem::is_directory(scaleFolder)) {
      std::fprintf(stderr, "overcoat-bench: --write-scale-painting %s: not a folder\n", scaleFolder.c_str());
      return 2;
    }
    try {
      const std::string path = (std::filesystem::path(scaleFolder) / "painting.cbor").string();
      overcoat::savePainting(makeScalePainting(session.strokes, scaleFolder), path);
      std::printf("%s: %zu strokes\n", path.c_str(), session.strokes);
      return 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "overcoat-bench: %s\n", e.what());
      return 1;
    }
  }

  if (!sessionFolder.empty()) {
    if (!std::filesystem::is_directory(sessionFolder)) {
      std::fprintf(stderr, "overcoat-bench: --write-session %s: not a folder\n", sessionFolder.c_str());
      return 2;
    }
    try {
      const overcoat::InputScript script = makeHeavySculptSession(session, sessionFolder);
      const std::string path = (std::filesystem::path(sessionFolder) / "session.json").string();
      const std::string text =
          overcoat::inputScriptToJson(script, [](const overcoat::ScriptProxy& p) { return p.file; }).dump() + "\n";
      if (!writeAtomically(path, text)) {
        std::fprintf(stderr, "overcoat-bench: cannot write %s\n", path.c_str());
        return 1;
      }
      std::printf("%s: %zu sculpts, %zu strokes\n", path.c_str(), session.sculpts, session.strokes);
      return 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "overcoat-bench: %s\n", e.what());
      return 1;
    }
  }

  std::vector<CaseEntry> entries;
  for (CaseEntry& e : allCases())
    for (const std::string& n : e.names)
      if (selects(only, n)) {
        entries.push_back(std::move(e));
        break;
      }
  if (entries.empty()) {
    std::fprintf(stderr, "overcoat-bench: --only %s matches no case; the cases are:\n", only.c_str());
    for (const CaseEntry& e : allCases())
      for (const std::string& n : e.names) std::fprintf(stderr, "  %s\n", n.c_str());
    return 2;
  }
  if (!jsonPath.empty()) {
    const std::filesystem::path parent = std::filesystem::path(jsonPath).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent)) {
      std::fprintf(stderr, "overcoat-bench: --json %s: folder %s does not exist\n", jsonPath.c_str(),
                   parent.string().c_str());
      return 2;
    }
  }

  const std::string loadStart = loadAverage();
  const double runStart = nowSeconds();
  std::printf("overcoat-bench%s: %s, %u hardware threads, TBB %d threads; load average at start %s\n",
              options.quick ? " --quick" : "", cpuModel().c_str(), hardwareThreads(), tbb::info::default_concurrency(),
              loadStart.c_str());

  nlohmann::json results = nlohmann::json::array(), cases = nlohmann::json::array();
  int failures = 0;
  for (const CaseEntry& e : entries) {
    std::string label = e.names.front();
    for (std::size_t i = 1; i < e.names.size(); ++i) label += ", " + e.names[i];
    const double load0 = loadAverage1Minute(), t0 = nowSeconds();
    std::printf("\n== %s (load %.2f)\n", label.c_str(), load0);
    std::fflush(stdout);
    BenchResults got;
    try {
      got = e.run(options);
    } catch (const std::exception& ex) {
      std::fprintf(stderr, "overcoat-bench: case %s failed: %s\n", label.c_str(), ex.what());
      ++failures;
      continue;
    }
    const double seconds = nowSeconds() - t0, load1 = loadAverage1Minute();
    for (const BenchResult& r : got) {
      if (!selects(only, caseOf(r.name))) continue;
      std::printf("  %-48s %12.4g %-10s", r.name.c_str(), r.value, r.unit.c_str());
      if (r.timed) std::printf(" [%.4g..%.4g, %d reps]", r.stats.min, r.stats.max, r.stats.repetitions);
      if (r.hasPeer()) std::printf("  peer %.4g (ratio %.3g): %s", r.peerValue, r.ratio(), r.peer.c_str());
      std::printf("  threads %d\n", r.threads);
      nlohmann::json j = toJson(r);
      j["load_start"] = load0;
      j["load_end"] = load1;
      results.push_back(j);
    }
    std::printf("  (%.1f s, load %.2f -> %.2f)\n", seconds, load0, load1);
    cases.push_back({{"names", e.names}, {"seconds", seconds}, {"load_start", load0}, {"load_end", load1}});
  }
  const std::string loadEnd = loadAverage();
  const double total = nowSeconds() - runStart;
  std::printf("\noverall %.1f s; load average at end %s%s\n", total, loadEnd.c_str(),
              failures ? "; some cases FAILED" : "");

  if (!jsonPath.empty()) {
    const nlohmann::json doc = {
        {"machine",
         {{"cpu", cpuModel()},
          {"hardware_threads", hardwareThreads()},
          {"tbb_threads", tbb::info::default_concurrency()},
          {"load_average_start", loadStart},
          {"load_average_end", loadEnd},
          {"quick", options.quick},
          {"seconds", total}}},
        {"cases", cases},
        {"results", results}};
    if (!writeAtomically(jsonPath, doc.dump(2) + "\n")) {
      std::fprintf(stderr, "overcoat-bench: cannot write %s\n", jsonPath.c_str());
      return 1;
    }
  }
  return failures ? 1 : 0;
}
