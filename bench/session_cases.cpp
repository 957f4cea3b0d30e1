#include "session_cases.h"

#include <tbb/info.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <string>

#include "cache/band_points.h"
#include "cache/eager_narrow_band.h"
#include "cache/field_cache.h"
#include "field/canvas_scene.h"
#include "geometry/triangle_closest_point.h"
#include "heavy_sculpt_session.h"
#include "paint/document.h"
#include "paint/document_canvas.h"
#include "paint/paint_report.h"
#include "paint/script_replay.h"

namespace overcoat::bench {
namespace {

struct Percentiles {
  double median = 0.0, p90 = 0.0, p99 = 0.0, max = 0.0;
};
Percentiles percentilesOf(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * double(v.size())))]; };
  return {at(0.5), at(0.9), at(0.99), v.back()};
}
nlohmann::json toJson(const Percentiles& p) {
  return {{"median", p.median}, {"p90", p.p90}, {"p99", p.p99}, {"max", p.max}};
}

struct Replayed {
  ReplayResult result;
  double seconds = 0.0;
  Percentiles strokeMs, sculptMs;  // per action
};

Replayed replay(const InputScript& script, FieldMode mode) {
  ReplayOptions options;
  options.mode = mode;
  Replayed r;
  const double t0 = nowSeconds();
  r.result = replayInputScript(script, options);
  r.seconds = nowSeconds() - t0;
  std::map<std::size_t, std::pair<bool, double>> actions;  // action -> (is stroke, ms)
  for (const StrokeReport& s : r.result.report.strokes) actions[s.action] = {s.kind == "stroke", s.milliseconds};
  std::vector<double> strokes, sculpts;
  for (const auto& [action, a] : actions) (a.first ? strokes : sculpts).push_back(a.second);
  r.strokeMs = percentilesOf(strokes);
  r.sculptMs = percentilesOf(sculpts);
  return r;
}

// The symmetric Hausdorff distance between two strokes as polylines (world units): the
// largest distance from a point of either curve to the other curve. Points along each
// segment are taken at most `stepWorld` apart, so the figure is within stepWorld of the
// exact one. (Between the vertices alone it would count two samplings of one curve as
// different curves: refinement inserts points where depths move.)
double polylineHausdorff(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double stepWorld) {
  const auto distanceToCurve = [](const Vec3& p, const std::vector<Vec3>& curve) {
    if (curve.size() == 1) return (p - curve.front()).norm();
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
      const double t = closestParameterOnSegment(p, curve[i], curve[i + 1]);
      best = std::min(best, (p - (curve[i] + t * (curve[i + 1] - curve[i]))).norm());
    }
    return best;
  };
  const auto oneWay = [&](const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
    double worst = from.empty() ? 0.0 : distanceToCurve(from.back(), to);
    for (std::size_t i = 0; i + 1 < from.size(); ++i) {
      const int steps = std::max(1, static_cast<int>(std::ceil((from[i + 1] - from[i]).norm() / stepWorld)));
      for (int k = 0; k < steps; ++k)
        worst = std::max(worst, distanceToCurve(from[i] + (double(k) / steps) * (from[i + 1] - from[i]), to));
    }
    return worst;
  };
  if (a.empty() || b.empty()) return a.empty() && b.empty() ? 0.0 : std::numeric_limits<double>::infinity();
  return std::max(oneWay(a, b), oneWay(b, a));
}

}  // namespace

BenchResults sessionHeavySculptCase(const BenchOptions& options) {
  struct Size {
    std::size_t sculpts, strokes;
    bool exact;  // replay the exact field too (at 10,000 sculpts that takes hours, so it is not run)
  };
  const std::vector<Size> sizes = options.quick
                                      ? std::vector<Size>{{0, 20, true}, {100, 30, true}}
                                      : std::vector<Size>{{0, 300, true}, {100, 300, true}, {1000, 3000, true}, {10000, 3000, false}};
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("overcoat-bench-session-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  BenchResults out;
  for (const Size& size : sizes) {
    SessionShape shape;
    shape.sculpts = size.sculpts;
    shape.strokes = size.strokes;
    const InputScript script = makeHeavySculptSession(shape, folder.string());
    // The headline (the case's own name): 1,000 sculpts, or with --quick the largest run.
    const bool headline = options.quick ? &size == &sizes.back() : size.sculpts == 1000;
    const std::string name = headline ? std::string("session.heavy_sculpt")
                                      : "session.heavy_sculpt." + std::to_string(size.sculpts) + "_sculpts";
    std::printf("  %s: %zu sculpts, %zu strokes: %s ...\n", name.c_str(), size.sculpts, size.strokes,
                size.exact ? "exact" : "cached only");
    std::fflush(stdout);
    const Replayed exact = size.exact ? replay(script, FieldMode::Exact) : Replayed{};
    if (size.exact) std::printf("    exact %.1f s; cached ...\n", exact.seconds);
    std::fflush(stdout);
    const Replayed cached = replay(script, FieldMode::Cached);
    std::printf("    cached %.1f s\n", cached.seconds);
    std::fflush(stdout);

    // The same strokes and pieces, and how far the cached ones lie from the exact ones.
    const Painting& pe = exact.result.painting;
    const Painting& pc = cached.result.painting;
    std::map<std::pair<std::size_t, std::size_t>, const PaintingStroke*> exactPieces;
    for (const PaintingStroke& s : pe.strokes) exactPieces[{s.action, s.piece}] = &s;
    const ProxyCacheReport& cacheReport = cached.result.report.caches.front();
    const double h = cacheReport.voxelSize;
    // Two strokes agree when they lie within a voxel of each other as curves.
    const auto withinAVoxel = [h](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
      return polylineHausdorff(a, b, 0.1 * h) <= h;
    };
    std::size_t matched = 0, within = 0;
    for (const PaintingStroke& s : pc.strokes) {
      const auto found = exactPieces.find({s.action, s.piece});
      if (found == exactPieces.end() || found->second->pieces != s.pieces) continue;
      ++matched;
      if (withinAVoxel(s.pointsWorld, found->second->pointsWorld)) ++within;
    }
    // The sculpt strokes' own agreement: each sculpt is embedded on the field the earlier
    // ones made, so a difference in one moves the surface under every later stroke.
    std::map<std::size_t, std::vector<const PaintingSculpt*>> exactSculpts, cachedSculpts;  // by action
    for (const PaintingSculpt& s : pe.sculpts) exactSculpts[s.action].push_back(&s);
    for (const PaintingSculpt& s : pc.sculpts) cachedSculpts[s.action].push_back(&s);
    std::size_t sculptsMatched = 0, sculptsWithin = 0;
    for (const auto& [action, cachedPieces] : cachedSculpts) {
      const auto found = exactSculpts.find(action);
      if (found == exactSculpts.end() || found->second.size() != cachedPieces.size()) continue;
      for (std::size_t k = 0; k < cachedPieces.size(); ++k) {
        ++sculptsMatched;
        if (withinAVoxel(cachedPieces[k]->pointsWorld, found->second[k]->pointsWorld)) ++sculptsWithin;
      }
    }
    // The cache's own share: the exact painting's sculpts in both fields, so that only the
    // cache differs, and its paint strokes embedded again on a cache of that canvas (the
    // session paints every stroke after its last sculpt, so the exact painting's strokes
    // are what the exact field gives there).
    std::size_t sameSculptsMatched = 0, sameSculptsWithin = 0;
    if (size.exact) {
      CanvasOptions cachedOptions;
      cachedOptions.mode = FieldMode::Cached;
      const Document exactDocument(pe);
      const std::unique_ptr<DocumentCanvas> canvas = canvasOfPainting(pe, cachedOptions);
      for (const DocumentAction& action : exactDocument.state().actions) {
        if (action.input.type != ActionType::Stroke) continue;
        const ActionEmbedding again = embedAction(*canvas, exactDocument.state(), action.input);
        if (again.action.pieces.size() != action.pieces.size()) continue;
        for (std::size_t k = 0; k < action.pieces.size(); ++k) {
          ++sameSculptsMatched;
          if (withinAVoxel(again.action.pieces[k].pointsWorld, action.pieces[k].pointsWorld)) ++sameSculptsWithin;
        }
      }
    }
    std::size_t polished = 0;
    for (const StrokeReport& r : cached.result.report.strokes) polished += r.polished ? 1 : 0;

    // The final sculpted field, cached against exact on band points around level 0.
    CanvasScene scene;
    const ScriptProxy& sp = script.proxies.front();
    Proxy& proxy = scene.addProxy(sp.name, sp.path, sp.worldFromMesh);
    for (const PaintingSculpt& s : pc.sculpts) proxy.field->addSculpt({s.pointsWorld, s.radius, s.amplitude});
    FieldCache probeCache(*proxy.field);
    const BandPoints band = sampleBandPoints(*proxy.field, 0.0, 3.0 * h, options.quick ? 2000 : 20000, 11);
    std::vector<FieldSample> probe;
    probeCache.sampleBatch(band.pointsWorld, probe);
    std::vector<double> error(probe.size());
    std::size_t flipsBeyond = 0;
    for (std::size_t i = 0; i < probe.size(); ++i) {
      error[i] = std::abs(probe[i].value - band.samples[i].value) / h;
      if ((probe[i].value < 0.0) != (band.samples[i].value < 0.0) &&
          std::abs(band.samples[i].value) > probeCache.toleranceVoxels() * h)
        ++flipsBeyond;
    }
    const Percentiles err = percentilesOf(error);

    // Memory: the session's cache against OpenVDB's eager band over the same levels.
    double lo = 0.0, hi = 0.0;
    for (const ScriptAction& a : script.actions) {
      lo = std::min({lo, a.tool.level, a.tool.crossesLevels() ? a.tool.endLevel : 0.0});
      hi = std::max({hi, a.tool.level, a.tool.crossesLevels() ? a.tool.endLevel : 0.0});
    }
    const double reach = 3.0 + std::sqrt(3.0);
    const EagerNarrowBand eager = buildEagerNarrowBand(proxy.field->meshDistance().mesh(), h, probeCache.voxelOriginWorld(),
                                                       hi / h + reach, -lo / h + reach);

    BenchResult total = plainResult(name, cached.seconds, "s");
    if (size.exact) {
      total.peer = "exact field, same session, same run";
      total.peerValue = exact.seconds;
    }
    total.threads = tbb::info::default_concurrency();
    total.extra = {
        {"sculpts", size.sculpts},
        {"strokes", size.strokes},
        {"proxy_triangles", sessionProxyMesh().triangles.size()},
        {"speedup", size.exact ? nlohmann::json(exact.seconds / cached.seconds) : nlohmann::json()},
        {"exact", size.exact ? nlohmann::json{{"seconds", exact.seconds},
                                              {"stroke_ms", toJson(exact.strokeMs)},
                                              {"sculpt_ms", toJson(exact.sculptMs)},
                                              {"pieces", pe.strokes.size()}}
                             : nlohmann::json()},
        {"cached", {{"seconds", cached.seconds}, {"stroke_ms", toJson(cached.strokeMs)}, {"sculpt_ms", toJson(cached.sculptMs)},
                    {"pieces", pc.strokes.size()}, {"polished", polished}, {"cache", fieldCacheStatsToJson(cacheReport.stats)}}},
        {"same_pieces", size.exact ? nlohmann::json(pe.strokes.size() == pc.strokes.size() && matched == pc.strokes.size())
                                   : nlohmann::json()},
        {"pieces_matched", size.exact ? nlohmann::json(matched) : nlohmann::json()},
        {"pieces_within_1_voxel",
         size.exact && matched ? nlohmann::json(double(within) / double(matched)) : nlohmann::json()},
        {"sculpts_matched", size.exact ? nlohmann::json(sculptsMatched) : nlohmann::json()},
        {"sculpts_within_1_voxel",
         size.exact && sculptsMatched ? nlohmann::json(double(sculptsWithin) / double(sculptsMatched)) : nlohmann::json()},
        {"same_sculpts_pieces_matched", size.exact ? nlohmann::json(sameSculptsMatched) : nlohmann::json()},
        {"pieces_within_1_voxel_same_sculpts",
         size.exact && sameSculptsMatched ? nlohmann::json(double(sameSculptsWithin) / double(sameSculptsMatched))
                                          : nlohmann::json()},
        {"band_error_voxels", toJson(err)},
        {"band_sign_flips_beyond_tolerance", flipsBeyond},
        {"band_points", probe.size()},
        {"cache_bytes", cacheReport.stats.bytes},
        {"eager_bytes", eager.bytes},
        {"eager_band_voxels", {{"exterior", hi / h + reach}, {"interior", -lo / h + reach}}},
        {"memory_ratio", double(cacheReport.stats.bytes) / double(eager.bytes)}};
    out.push_back(total);
    BenchResult median = plainResult(
        "session.heavy_sculpt." + std::to_string(size.sculpts) + "_sculpts.stroke_median", cached.strokeMs.median, "ms/stroke");
    if (size.exact) {
      median.peer = "exact field, same strokes";
      median.peerValue = exact.strokeMs.median;
    }
    median.extra = {{"cached_p99", cached.strokeMs.p99},
                    {"exact_p99", size.exact ? nlohmann::json(exact.strokeMs.p99) : nlohmann::json()}};
    out.push_back(median);
  }
  std::error_code ignored;
  std::filesystem::remove_all(folder, ignored);
  return out;
}

}  // namespace overcoat::bench
