// The document side of the app (app.h): the task FIFO, the worker, and every change to the
// document: strokes and sculpts, erasing, undo and redo, proxies, re-embedding.

#include <GLFW/glfw3.h>

#include <algorithm>
#include <filesystem>

#include "app/app.h"
#include "app/compound_command.h"
#include "app/document_loader.h"
#include "paint/document_commands.h"
#include "paint/script_replay.h"
#include "paint/stroke_seed.h"
#include "util/error.h"

namespace overcoat::app {
namespace {

bool sameCamera(const Camera& a, const Camera& b) {
  return a.eye == b.eye && a.target == b.target && a.up == b.up && a.projection == b.projection &&
         a.fovYDeg == b.fovYDeg && a.orthoHeight == b.orthoHeight && a.widthPixels == b.widthPixels &&
         a.heightPixels == b.heightPixels;
}

// Distance (pixels) from p to the polyline; infinity for an empty one.
double distanceToPath(const Vec2& p, const std::vector<Vec2>& path) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i == 0) {
      best = std::min(best, (p - path[0]).norm());
      continue;
    }
    const Vec2 a = path[i - 1], ab = path[i] - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * ab)).norm());
  }
  return best;
}

std::string uniqueName(const std::string& base, const std::function<bool(const std::string&)>& taken) {
  if (!taken(base)) return base;
  for (int i = 2;; ++i)
    if (!taken(base + "_" + std::to_string(i))) return base + "_" + std::to_string(i);
}

}  // namespace

void App::enqueue(std::function<void()> task) {
  tasks_.push_back(std::move(task));
  pumpTasks();
}

void App::startJob(std::function<void()> work, std::function<void()> done) {
  jobDone_ = std::move(done);
  job_.start(std::move(work));
}

void App::pumpTasks() {
  if (job_.finished()) {
    job_.take();
    std::function<void()> done = std::move(jobDone_);
    jobDone_ = nullptr;
    jobLabel_.clear();
    if (done) done();
  }
  // Run tasks in order until one starts a job (the rest wait for it).
  while (job_.idle() && !tasks_.empty()) {
    std::function<void()> task = std::move(tasks_.front());
    tasks_.pop_front();
    task();
  }
}

bool App::busy() const { return !job_.idle() || !tasks_.empty(); }

void App::execute(std::unique_ptr<DocumentCommand> command) {
  try {
    document_.execute(std::move(command));
  } catch (const Error& e) {
    post(MessageLevel::Error, e.what());
    return;
  }
  documentChanged();
}

void App::documentChanged() {
  canvas_->sync(document_.state());
  const DocumentState& state = document_.state();
  for (const ScriptProxy& p : state.proxies) {
    const std::string error = canvas_->error(p.name);
    if (!error.empty() && reportedProxyErrors_.insert(p.name + ": " + error).second)
      post(MessageLevel::Error, "proxy '" + p.name + "' cannot be painted on: " + error);
  }
  if (!state.findProxy(selectedProxy_)) selectedProxy_ = state.proxies.empty() ? "" : state.proxies.front().name;
  sceneStale_ = true;
  viewDirty_ = true;
}

void App::undo() {
  enqueue([this] {
    if (document_.undo())
      documentChanged();
    else
      post(MessageLevel::Info, "nothing to undo");
  });
}

void App::redo() {
  enqueue([this] {
    if (document_.redo())
      documentChanged();
    else
      post(MessageLevel::Info, "nothing to redo");
  });
}

void App::finishStroke() {
  if (settings_.tool == PaintTool::Erase) {
    eraseAlong(erasePath_, 0.5 * settings_.brush.widthPixels + 4.0);
    erasePath_.clear();
    return;
  }
  ScriptAction action;
  capture_.end(action.sPixels, action.pressure);
  if (action.sPixels.size() < 2) {
    post(MessageLevel::Info, "a click paints nothing: drag to paint a stroke");
    return;
  }
  action.proxy = selectedProxy_;
  stats_.strokeReleased(FrameStats::Clock::now(), action.sPixels.size());
  if (settings_.tool == PaintTool::Sculpt) {
    action.type = ActionType::Sculpt;
    action.tool.level = settings_.level;
    action.heightWorld = settings_.sculptHeightWorld;
    action.radiusWorld = settings_.sculptRadiusWorld;
  } else {
    action.type = ActionType::Stroke;
    action.tool = settings_.toolSettings();
    action.hasJitter = settings_.jitter.amount > 0.0;
    action.brush = settings_.brush;
  }
  submitAction(std::move(action));
}

void App::submitAction(ScriptAction action) {
  const Camera camera = captureCamera_;
  const PaintSettings settings = settings_;
  enqueue([this, action, camera, settings]() mutable {
    const DocumentState& state = document_.state();
    // The stroke's view: a camera of the document if it is the same view, else a new one.
    std::optional<ScriptCamera> newCamera;
    for (const ScriptCamera& c : state.cameras)
      if (sameCamera(c.camera, camera)) action.camera = c.name;
    if (action.camera.empty()) {
      newCamera = ScriptCamera{uniqueName("view", [&](const std::string& n) { return state.findCamera(n) != nullptr; }), camera};
      action.camera = newCamera->name;
    }
    StrokeSeeder seeder(state.seed);  // each stroke its own fuzz, whatever was deleted before it
    for (const DocumentAction& a : state.actions)
      if (a.input.type == ActionType::Stroke) seeder.next(a.input);
    if (action.type == ActionType::Stroke) action.tool.jitter.seed = seeder.next(action);
    DocumentState view;  // what embedAction reads besides the canvas: proxies and cameras
    view.proxies = state.proxies;
    view.cameras = state.cameras;
    if (newCamera) view.cameras.push_back(*newCamera);
    auto result = std::make_shared<std::optional<ActionEmbedding>>();
    auto error = std::make_shared<std::string>();
    jobLabel_ = action.type == ActionType::Sculpt ? "sculpting" : "embedding the stroke";
    startJob(
        [this, view = std::move(view), action, result, error] {
          try {
            *result = embedAction(*canvas_, view, action);
          } catch (const std::exception& e) {
            *error = e.what();
          }
        },
        [this, result, error, newCamera, settings, action] {
          if (!result->has_value()) {
            stats_.strokeEmbedded(0, false);
            post(MessageLevel::Error, (action.type == ActionType::Sculpt ? "sculpt failed: " : "stroke not embedded: ") + *error);
            return;
          }
          const ActionEmbedding& embedding = **result;
          std::vector<std::unique_ptr<DocumentCommand>> parts;
          if (!(settings == document_.state().settings)) parts.push_back(setSettingsCommand(settings));
          if (newCamera) parts.push_back(setCameraCommand(*newCamera));
          parts.push_back(addActionCommand(embedding.action));
          const std::uint64_t before = document_.revision();
          execute(compoundCommand(action.type == ActionType::Sculpt ? "Sculpt" : "Paint stroke", std::move(parts)));
          stats_.strokeEmbedded(document_.revision(), document_.revision() != before);
          if (!embedding.reports.empty()) {
            lastEmbedMs_ = embedding.reports.front().milliseconds;
            if (!embedding.reports.front().anyHit)
              post(MessageLevel::Warning, "the stroke missed the level it was aimed at; it was placed by the fallback depth");
          }
        });
  });
}

void App::eraseAlong(const std::vector<Vec2>& pathPixels, double radiusPixels) {
  const Camera camera = captureCamera_;
  enqueue([this, pathPixels, radiusPixels, camera] {
    const DocumentState& state = document_.state();
    std::vector<std::size_t> hit;
    for (std::size_t i = 0; i < state.actions.size(); ++i) {
      bool touched = false;
      for (const PaintingStroke& piece : state.actions[i].pieces)
        for (const Vec3& p : piece.pointsWorld) {
          if (touched) break;
          if (camera.projection == Projection::Perspective && camera.viewDepth(p) <= 0.0) continue;
          const Vec2 s = camera.project(p);
          touched = s.allFinite() && distanceToPath(s, pathPixels) <= radiusPixels;
        }
      if (touched) hit.push_back(i);
    }
    if (hit.empty()) {
      post(MessageLevel::Info, "the eraser touched no stroke");
      return;
    }
    execute(removeActionsCommand(hit));
  });
}

void App::setDocument(Document document, const std::string& origin) {
  document_ = std::move(document);
  CanvasOptions options = canvas_ ? canvas_->options() : CanvasOptions{};
  canvas_ = std::make_unique<DocumentCanvas>(options);
  reportedProxyErrors_.clear();
  settings_ = document_.state().settings;
  selectedProxy_.clear();
  autosavedRevision_ = document_.revision();
  documentChanged();
  const DocumentState& state = document_.state();
  if (!state.cameras.empty())
    viewport_.setFrom(state.cameras.front().camera);
  else
    frameAll();
  for (const ScriptProxy& p : state.proxies)
    if (p.missing) post(MessageLevel::Error, "proxy '" + p.name + "': the mesh file " + p.path + " is missing");
  if (!origin.empty()) post(MessageLevel::Info, "opened " + origin);
}

void App::setCanvasMode(FieldMode mode) {
  enqueue([this, mode] {
    CanvasOptions options = canvas_->options();
    if (options.mode == mode) return;
    options.mode = mode;
    canvas_ = std::make_unique<DocumentCanvas>(options);
    reportedProxyErrors_.clear();
    documentChanged();
    post(MessageLevel::Info, mode == FieldMode::Cached ? "strokes now embed on the sparse cache" : "strokes now embed on the exact field");
  });
}

void App::importProxy(const std::string& path) {
  enqueue([this, path] {
    namespace fs = std::filesystem;
    if (!fs::is_regular_file(path)) {
      post(MessageLevel::Error, path + ": no such mesh file");
      return;
    }
    const DocumentState& state = document_.state();
    ScriptProxy proxy;
    proxy.name = uniqueName(fs::path(path).stem().string(), [&](const std::string& n) { return state.findProxy(n) != nullptr; });
    proxy.file = fs::absolute(path).lexically_normal().string();
    proxy.path = proxy.file;
    const std::string name = proxy.name;
    execute(addProxyCommand(std::move(proxy)));
    if (!canvas_->exactField(name)) {
      // The mesh was refused (documentChanged said why): take the import back.
      if (document_.undo()) documentChanged();
      return;
    }
    selectedProxy_ = name;
    if (document_.state().proxies.size() == 1) frameAll();
    post(MessageLevel::Info, "imported proxy '" + name + "' from " + path);
  });
}

void App::reembedWithProxies(std::vector<ScriptProxy> proxies, const std::string& name) {
  enqueue([this, proxies = std::move(proxies), name] {
    DocumentState state = document_.state();
    state.proxies = proxies;
    auto actions = std::make_shared<std::vector<DocumentAction>>();
    auto error = std::make_shared<std::string>();
    const CanvasOptions options = canvas_->options();
    const std::string file = document_.path().empty() ? "untitled" : document_.path();
    jobLabel_ = "re-embedding every stroke";
    startJob(
        [state = std::move(state), actions, error, options, file] {
          try {
            *actions = reembedActions(state, file, options);
          } catch (const std::exception& e) {
            *error = e.what();
          }
        },
        [this, proxies, actions, error, name] {
          if (!error->empty()) {
            post(MessageLevel::Error, "re-embedding failed, nothing changed: " + *error);
            return;
          }
          execute(replaceCanvasCommand(name, proxies, std::move(*actions)));
          post(MessageLevel::Info, name + ": done");
        });
  });
}

Aabb App::contentBounds() const {
  Aabb bounds;
  for (const ScriptProxy& p : document_.state().proxies)
    if (const ProxyField* f = canvas_->exactField(p.name)) bounds.extend(f->meshDistance().bounds());
  for (const DocumentAction& a : document_.state().actions) {
    for (const PaintingStroke& s : a.pieces)
      for (const Vec3& p : s.pointsWorld) bounds.extend(p);
    for (const PaintingSculpt& s : a.sculpts)
      for (const Vec3& p : s.pointsWorld) bounds.extend(p);
  }
  return bounds;
}

void App::frameAll() {
  const Aabb bounds = contentBounds();
  if (bounds.empty()) return;
  viewport_.frame(bounds);
  viewDirty_ = true;
}

}  // namespace overcoat::app
