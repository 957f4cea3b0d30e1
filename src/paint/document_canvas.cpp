#include "paint/document_canvas.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <set>

#include "embed/cached_embedding.h"
#include "embed/sculpt_tool.h"
#include "util/error.h"

namespace overcoat {
namespace {

bool sameSculpt(const PaintingSculpt& a, const SculptStroke& b) {
  return a.radius == b.radius && a.amplitude == b.amplitude && a.pointsWorld == b.pointsWorld;
}

// The sculpts the document puts on `proxy`, in paint order (pointers: a sync runs after every
// action, and copying every stroke each time made long sessions quadratic).
std::vector<const PaintingSculpt*> documentSculpts(const DocumentState& state, const std::string& proxy) {
  std::vector<const PaintingSculpt*> out;
  for (const DocumentAction& a : state.actions)
    if (a.input.proxy == proxy)
      for (const PaintingSculpt& s : a.sculpts) out.push_back(&s);
  return out;
}

void insertActionLevels(std::set<double>& levels, const ScriptAction& a, const std::string& proxy) {
  if (a.proxy != proxy) return;
  levels.insert(a.tool.level);
  if (a.type == ActionType::Stroke && a.tool.crossesLevels()) levels.insert(a.tool.endLevel);
}

// The levels the document paints `proxy` on, and those the tool settings would paint next.
std::vector<double> documentLevels(const DocumentState& state, const std::string& proxy) {
  std::set<double> levels = {0.0};
  for (const DocumentAction& a : state.actions) insertActionLevels(levels, a.input, proxy);
  levels.insert(state.settings.level);
  if (state.settings.tool == PaintTool::Hair || state.settings.tool == PaintTool::Feather)
    levels.insert(state.settings.endLevel);
  return {levels.begin(), levels.end()};
}

}  // namespace

std::vector<double> actionLevels(const std::vector<ScriptAction>& actions, const std::string& proxy) {
  std::set<double> levels = {0.0};
  for (const ScriptAction& a : actions) insertActionLevels(levels, a, proxy);
  return {levels.begin(), levels.end()};
}

void DocumentCanvas::sync(const DocumentState& state) {
  syncedActions_ = state.actions.size();
  // Drop proxies the document no longer has.
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (state.findProxy(it->first)) {
      ++it;
      continue;
    }
    const std::string name = it->first;
    it = entries_.erase(it);  // the cache (and its background fill) first, then its field
    scene_.remove(name);
  }

  for (const ScriptProxy& p : state.proxies) {
    auto found = entries_.find(p.name);
    if (found != entries_.end() && (found->second.path != p.path || found->second.worldFromMesh != p.worldFromMesh)) {
      entries_.erase(found);
      scene_.remove(p.name);
      found = entries_.end();
    }
    if (found == entries_.end()) {
      Entry entry;
      entry.path = p.path;
      entry.worldFromMesh = p.worldFromMesh;
      try {
        Proxy& proxy = scene_.addProxy(p.name, p.path, p.worldFromMesh);
        if (options_.mode == FieldMode::Cached)
          entry.cache = std::make_unique<FieldCache>(*proxy.field, options_.cache);
      } catch (const Error& e) {
        scene_.remove(p.name);
        entry.error = e.what();
        entry.failure = std::current_exception();
      }
      found = entries_.emplace(p.name, std::move(entry)).first;
    }
    Entry& entry = found->second;
    Proxy* proxy = scene_.find(p.name);
    if (!proxy) continue;

    // Take back sculpts beyond the common prefix, then add the document's.
    const std::vector<const PaintingSculpt*> wanted = documentSculpts(state, p.name);
    std::size_t common = 0;
    while (common < wanted.size() && common < entry.sculpts.size() && sameSculpt(*wanted[common], entry.sculpts[common]))
      ++common;
    // The cache sees the field's sculpt revision change and catches up on its next query.
    // Its background fill reads the field: held while the sculpts change.
    std::optional<FieldCache::PrefillPause> pause;
    if (entry.cache && (entry.sculpts.size() > common || wanted.size() > common)) pause.emplace(*entry.cache);
    while (entry.sculpts.size() > common) {
      proxy->field->removeLastSculpt();
      entry.sculpts.pop_back();
    }
    for (std::size_t i = common; i < wanted.size(); ++i) addSculpt(entry, *proxy->field, *wanted[i]);
    pause.reset();
    if (entry.cache) {
      addLevels(p.name, documentLevels(state, p.name));
      if (options_.prefillBands) entry.cache->startPrefill();  // once; it follows later levels itself
    }
  }
}

void DocumentCanvas::addSculpt(Entry& entry, ProxyField& field, const PaintingSculpt& sculpt) {
  const SculptStroke s{sculpt.pointsWorld, sculpt.radius, sculpt.amplitude};
  field.addSculpt(s);
  entry.sculpts.push_back(s);
}

void DocumentCanvas::syncAppended(const DocumentState& state) {
  if (state.actions.size() <= syncedActions_) return sync(state);
  for (std::size_t a = syncedActions_; a < state.actions.size(); ++a) {
    const std::string& name = state.actions[a].input.proxy;
    if (entries_.find(name) == entries_.end() || !scene_.find(name)) return sync(state);
  }
  for (std::size_t a = syncedActions_; a < state.actions.size(); ++a) {
    const DocumentAction& appended = state.actions[a];
    Entry& entry = entries_.find(appended.input.proxy)->second;
    Proxy* proxy = scene_.find(appended.input.proxy);
    if (!appended.sculpts.empty()) {
      std::optional<FieldCache::PrefillPause> pause;
      if (entry.cache) pause.emplace(*entry.cache);
      for (const PaintingSculpt& s : appended.sculpts) addSculpt(entry, *proxy->field, s);
    }
    if (entry.cache) {
      std::set<double> levels;
      insertActionLevels(levels, appended.input, appended.input.proxy);
      addLevels(appended.input.proxy, {levels.begin(), levels.end()});
    }
  }
  syncedActions_ = state.actions.size();
}

void DocumentCanvas::addLevels(const std::string& proxy, const std::vector<double>& levels) {
  const auto it = entries_.find(proxy);
  if (it == entries_.end() || !it->second.cache) return;
  std::vector<double> active = it->second.cache->activeLevels();  // sorted, each once
  const std::size_t before = active.size();
  for (double l : levels)
    if (!std::binary_search(active.begin(), active.begin() + before, l)) active.push_back(l);
  if (active.size() > before) it->second.cache->setActiveLevels(std::move(active));  // sorts, drops repeats
}

const ProxyField* DocumentCanvas::exactField(const std::string& proxy) const {
  const Proxy* p = scene_.find(proxy);
  return p ? p->field.get() : nullptr;
}

std::shared_ptr<const ProxyField> DocumentCanvas::sharedExactField(const std::string& proxy) const {
  const Proxy* p = scene_.find(proxy);
  return p ? p->field : nullptr;
}

const CanvasField* DocumentCanvas::paintField(const std::string& proxy) const {
  if (const FieldCache* c = cache(proxy)) return c;
  return exactField(proxy);
}

const FieldCache* DocumentCanvas::cache(const std::string& proxy) const {
  const auto it = entries_.find(proxy);
  return it == entries_.end() ? nullptr : it->second.cache.get();
}

const MeshReport* DocumentCanvas::meshReport(const std::string& proxy) const {
  const Proxy* p = scene_.find(proxy);
  return p ? &p->report : nullptr;
}

std::string DocumentCanvas::error(const std::string& proxy) const {
  const auto it = entries_.find(proxy);
  if (it == entries_.end()) return "proxy '" + proxy + "' is not in the canvas";
  return it->second.error;
}

void DocumentCanvas::rethrowError(const std::string& proxy) const {
  const auto it = entries_.find(proxy);
  if (it != entries_.end() && it->second.failure) std::rethrow_exception(it->second.failure);
}

std::unique_ptr<DocumentCanvas> canvasOfPainting(const Painting& painting, CanvasOptions options) {
  auto canvas = std::make_unique<DocumentCanvas>(std::move(options));
  canvas->sync(Document(painting).state());
  return canvas;
}

ActionEmbedding embedAction(const DocumentCanvas& canvas, const DocumentState& state, const ScriptAction& action) {
  const auto start = std::chrono::steady_clock::now();
  const ProxyField* exact = canvas.exactField(action.proxy);
  if (!exact) throw ArgumentError("proxy '" + action.proxy + "'", "has no field: " + canvas.error(action.proxy));
  const ScriptCamera* camera = state.findCamera(action.camera);
  if (!camera) throw ArgumentError("stroke", "unknown camera '" + action.camera + "'");
  const FieldCache* cache = canvas.cache(action.proxy);
  const CanvasOptions& options = canvas.options();

  StrokeEmbedderOptions embedOptions = options.embedder;
  if (embedOptions.lengthScaleWorld <= 0.0) {
    // The proxy mesh's own size: fixed while sculpting grows the field's bounds.
    const double half = 0.5 * exact->meshDistance().bounds().extent().maxCoeff();
    embedOptions.lengthScaleWorld = half > 0.0 ? half : 1.0;
  }
  const StrokeEmbedder embedder(*canvas.paintField(action.proxy), embedOptions);

  ScreenStroke screen;
  screen.sPixels = action.sPixels;
  screen.pressure = action.pressure;
  screen.widthPixels = action.type == ActionType::Stroke ? action.brush.widthPixels : 1.0;
  ToolSettings tool = action.tool;
  if (action.type == ActionType::Sculpt) tool = ToolSettings{EmbedTool::LevelSet, action.tool.level, 0.0, {}};

  StrokeEmbedding embedding = embedder.embed(camera->camera, screen, tool);

  ActionEmbedding result;
  result.action.input = action;
  for (EmbeddedStroke& piece : embedding.pieces) {
    StrokeReport report;
    report.piece = piece.piece;
    report.pieces = piece.pieceCount;
    report.splits = embedding.splits;
    report.inputPoints = action.sPixels.size();
    report.anyHit = embedding.anyHit;
    if (cache) {
      const CrossCheckResult check =
          crossCheckAndPolish(*cache, embedder, camera->camera, piece, options.polishIterations);
      report.maxErrorVoxels = check.maxErrorVoxels;
      report.polished = check.polished;
      if (check.polished) {
        report.polish = check.polish;
        report.polishExactPoints = check.exactPoints;
      }
    }
    report.points = piece.size();
    report.insertedPoints = piece.insertedPoints;
    report.fallbacks = piece.fallbacks;
    report.optimization = piece.optimization;

    if (action.type == ActionType::Stroke) {
      PaintingStroke s;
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
      result.action.pieces.push_back(std::move(s));
    } else {
      // Each piece's K is measured on the field before this action.
      const SculptStroke sculpt = makeSculptStroke(*exact, piece.pointsWorld, action.heightWorld, action.radiusWorld);
      PaintingSculpt s;
      s.proxy = action.proxy;
      s.pointsWorld = sculpt.pointsWorld;
      s.radius = sculpt.radius;
      s.amplitude = sculpt.amplitude;
      s.height = action.heightWorld;
      s.level = action.tool.level;
      report.kind = "sculpt";
      result.action.sculpts.push_back(std::move(s));
    }
    result.reports.push_back(std::move(report));
  }
  // The whole action's time: the cross-check, polish and the sculpt's measurement included.
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  for (StrokeReport& report : result.reports) report.milliseconds = ms;
  return result;
}

}  // namespace overcoat
