#include "paint/script_replay.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <set>

#include "embed/cached_embedding.h"
#include "embed/sculpt_tool.h"
#include "field/canvas_scene.h"
#include "util/error.h"

namespace overcoat {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::string actionPath(std::size_t i) { return "actions[" + std::to_string(i) + "]"; }

}  // namespace

ReplayResult replayInputScript(const InputScript& script, const ReplayOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ReplayResult result;
  result.painting.input = script;
  result.painting.embedding = options.mode == FieldMode::Cached ? "cached" : "exact";
  result.report.input = script.file;
  result.report.mode = result.painting.embedding;

  CanvasScene scene;
  for (std::size_t i = 0; i < script.proxies.size(); ++i) {
    const ScriptProxy& p = script.proxies[i];
    try {
      scene.addProxy(p.name, p.path, p.worldFromMesh);
    } catch (const Error& e) {
      throw FormatError(script.file, "proxies[" + std::to_string(i) + "].file", e.what());
    }
  }

  // Per proxy: the cache (cached mode) over the levels this script paints on, and 0.
  std::map<std::string, std::unique_ptr<FieldCache>> caches;
  if (options.mode == FieldMode::Cached) {
    for (const ScriptProxy& p : script.proxies) {
      std::set<double> levels = {0.0};
      for (const ScriptAction& a : script.actions) {
        if (a.proxy != p.name) continue;
        levels.insert(a.tool.level);
        if (a.type == ActionType::Stroke && a.tool.crossesLevels()) levels.insert(a.tool.endLevel);
      }
      auto cache = std::make_unique<FieldCache>(*scene.find(p.name)->field, options.cache);
      cache->setActiveLevels({levels.begin(), levels.end()});
      caches.emplace(p.name, std::move(cache));
    }
  }

  std::size_t seq = 0;
  for (std::size_t ai = 0; ai < script.actions.size(); ++ai) {
    const ScriptAction& action = script.actions[ai];
    const auto actionStart = std::chrono::steady_clock::now();
    Proxy& proxy = *scene.find(action.proxy);
    ProxyField& exact = *proxy.field;
    FieldCache* cache = caches.count(action.proxy) ? caches.at(action.proxy).get() : nullptr;
    const CanvasField& field = cache ? static_cast<const CanvasField&>(*cache) : exact;
    const Camera& camera = script.findCamera(action.camera)->camera;

    StrokeEmbedderOptions embedOptions = options.embedder;
    if (embedOptions.lengthScaleWorld <= 0.0) {
      // The proxy mesh's own size: fixed while sculpting grows the field's bounds.
      const double half = 0.5 * exact.meshDistance().bounds().extent().maxCoeff();
      embedOptions.lengthScaleWorld = half > 0.0 ? half : 1.0;
    }
    const StrokeEmbedder embedder(field, embedOptions);

    ScreenStroke screen;
    screen.sPixels = action.sPixels;
    screen.pressure = action.pressure;
    screen.widthPixels = action.type == ActionType::Stroke ? action.brush.widthPixels : 1.0;
    ToolSettings tool = action.tool;
    if (action.type == ActionType::Sculpt) tool = ToolSettings{EmbedTool::LevelSet, action.tool.level, 0.0, {}};

    StrokeEmbedding embedding;
    try {
      embedding = embedder.embed(camera, screen, tool);
    } catch (const ArgumentError& e) {
      throw FormatError(script.file, actionPath(ai), e.problem());
    }
    const double ms = millisecondsSince(actionStart);

    for (EmbeddedStroke& piece : embedding.pieces) {
      StrokeReport report;
      report.action = ai;
      report.piece = piece.piece;
      report.pieces = piece.pieceCount;
      report.splits = embedding.splits;
      report.inputPoints = action.sPixels.size();
      report.anyHit = embedding.anyHit;
      report.milliseconds = ms;
      if (cache) {
        const CrossCheckResult check = crossCheckAndPolish(*cache, embedder, camera, piece, options.polishIterations);
        report.maxErrorVoxels = check.maxErrorVoxels;
        report.polished = check.polished;
        if (check.polished) report.polish = check.polish;
      }
      report.points = piece.size();
      report.insertedPoints = piece.insertedPoints;
      report.fallbacks = piece.fallbacks;
      report.optimization = piece.optimization;

      if (action.type == ActionType::Stroke) {
        PaintingStroke s;
        s.action = ai;
        s.seq = ++seq;
        s.piece = piece.piece;
        s.pieces = piece.pieceCount;
        s.proxy = action.proxy;
        s.camera = action.camera;
        s.tool = action.tool;
        s.brush = action.brush;
        s.pointsWorld = piece.pointsWorld;
        for (const Ray& r : piece.problem.rays) s.rays.push_back(r.direction);
        s.widthWorld = piece.widthWorld;
        s.pressure = piece.pressure;
        s.sPixels = piece.sPixels;
        report.kind = "stroke";
        report.index = result.painting.strokes.size();
        result.painting.strokes.push_back(std::move(s));
      } else {
        // The kernel goes into the exact field; the cache forgets what it covers.
        SculptStroke sculpt;
        try {
          sculpt = makeSculptStroke(exact, piece.pointsWorld, action.heightWorld, action.radiusWorld);
        } catch (const ArgumentError& e) {
          throw FormatError(script.file, actionPath(ai), e.problem());
        }
        exact.addSculpt(sculpt);
        if (cache) cache->invalidate(sculpt.supportBounds());
        PaintingSculpt s;
        s.action = ai;
        s.proxy = action.proxy;
        s.pointsWorld = sculpt.pointsWorld;
        s.radius = sculpt.radius;
        s.amplitude = sculpt.amplitude;
        s.height = action.heightWorld;
        s.level = action.tool.level;
        report.kind = "sculpt";
        report.index = result.painting.sculpts.size();
        result.painting.sculpts.push_back(std::move(s));
      }
      result.report.strokes.push_back(std::move(report));
    }
  }

  for (const auto& [name, cache] : caches)
    result.report.caches.push_back({name, cache->voxelSize(), cache->toleranceVoxels(), cache->stats()});
  result.report.milliseconds = millisecondsSince(start);
  return result;
}

}  // namespace overcoat
