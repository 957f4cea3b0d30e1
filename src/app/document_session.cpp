#include "app/document_session.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>

#include "paint/compound_command.h"
#include "paint/document_commands.h"
#include "paint/sculpt_carry.h"
#include "paint/script_replay.h"
#include "paint/stroke_seed.h"
#include "util/error.h"

namespace overcoat::app {
namespace {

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

// The actions with a stroke point within `radiusPixels` of the path (pixels of `camera`).
std::vector<std::size_t> strokesUnderPath(const DocumentState& state, const std::vector<Vec2>& pathPixels,
                                          double radiusPixels, const Camera& camera) {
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
  return hit;
}

std::string formatWorldUnits(double d) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", d);
  return text;
}

std::string uniqueName(const std::string& base, const std::function<bool(const std::string&)>& taken) {
  if (!taken(base)) return base;
  for (int i = 2;; ++i)
    if (!taken(base + "_" + std::to_string(i))) return base + "_" + std::to_string(i);
}

}  // namespace

DocumentSession::DocumentSession(MessageLog& messages, std::function<double()> clockSeconds)
    : messages_(messages), clock_(std::move(clockSeconds)), canvas_(std::make_unique<DocumentCanvas>()) {
  documentChanged();
}

DocumentSession::~DocumentSession() {
  job_.cancel();  // closing the window does not wait out a long re-embed (uncancellable jobs are short)
  job_.wait();
}

void DocumentSession::post(MessageLevel level, const std::string& text) { messages_.post(level, text, clock_()); }

void DocumentSession::enqueue(std::function<void()> task) {
  tasks_.push_back(std::move(task));
  pump();
}

void DocumentSession::startJob(std::string label, std::function<void()> work, std::function<void()> done) {
  jobLabel_ = std::move(label);
  jobDone_ = std::move(done);
  jobCancellable_ = false;
  job_.start([work = std::move(work)](Interrupter&) { work(); });
}

void DocumentSession::startCancellableJob(std::string label, std::function<void(Interrupter&)> work,
                                          std::function<void(const JobEnd&)> done) {
  auto end = std::make_shared<JobEnd>();  // written by the worker, read in pump() after it
  jobLabel_ = std::move(label);
  jobDone_ = [done = std::move(done), end] { done(*end); };
  jobCancellable_ = true;
  job_.start([work = std::move(work), end](Interrupter& interrupter) {
    try {
      work(interrupter);
    } catch (const InterruptedError&) {
      end->cancelled = true;
    } catch (const std::exception& e) {
      end->error = e.what();
    }
  });
}

void DocumentSession::cancelJob() {
  if (jobCancellable()) job_.cancel();
}

void DocumentSession::pump() {
  if (job_.finished()) {
    job_.take();
    std::function<void()> done = std::move(jobDone_);
    jobDone_ = nullptr;
    jobLabel_.clear();
    jobCancellable_ = false;
    if (done) done();
  }
  // Run tasks in order until one starts a job (the rest wait for it).
  while (job_.idle() && !tasks_.empty()) {
    std::function<void()> task = std::move(tasks_.front());
    tasks_.pop_front();
    task();
  }
}

bool DocumentSession::busy() const { return !job_.idle() || !tasks_.empty(); }

void DocumentSession::finish() {
  while (busy()) {
    job_.wait();
    pump();
  }
}

void DocumentSession::execute(std::unique_ptr<DocumentCommand> command) {
  try {
    document_.execute(std::move(command));
  } catch (const Error& e) {
    post(MessageLevel::Error, e.what());
    return;
  }
  documentChanged();
}

void DocumentSession::documentChanged() {
  canvas_->sync(document_.state());
  const DocumentState& state = document_.state();
  for (const ScriptProxy& p : state.proxies) {
    const std::string error = canvas_->error(p.name);
    const std::string key = p.name + ": " + error;
    if (!error.empty() && std::find(reportedProxyErrors_.begin(), reportedProxyErrors_.end(), key) == reportedProxyErrors_.end()) {
      reportedProxyErrors_.push_back(key);
      post(MessageLevel::Error, "proxy '" + p.name + "' cannot be painted on: " + error);
    }
  }
  if (!state.findProxy(selectedProxy_)) selectedProxy_ = state.proxies.empty() ? "" : state.proxies.front().name;
  ++changes_;
}

void DocumentSession::undo() {
  enqueue([this] {
    if (document_.undo())
      documentChanged();
    else
      post(MessageLevel::Info, "nothing to undo");
  });
}

void DocumentSession::redo() {
  enqueue([this] {
    if (document_.redo())
      documentChanged();
    else
      post(MessageLevel::Info, "nothing to redo");
  });
}

void DocumentSession::paint(ScriptAction action, const Camera& camera, const PaintSettings& settings,
                            std::function<void(bool added)> done) {
  if (action.proxy.empty()) action.proxy = selectedProxy_;  // the selection when it was painted
  enqueue([this, action, camera, settings, done]() mutable {
    const DocumentState& state = document_.state();
    // The stroke's view: a camera of the document if it is the same view, else a new one.
    std::optional<ScriptCamera> newCamera;
    for (const ScriptCamera& c : state.cameras)
      if (sameView(c.camera, camera)) action.camera = c.name;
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
    startJob(
        action.type == ActionType::Sculpt ? "sculpting" : "embedding the stroke",
        [this, view = std::move(view), action, result, error] {
          try {
            *result = embedAction(*canvas_, view, action);
          } catch (const std::exception& e) {
            *error = e.what();
          }
        },
        [this, result, error, newCamera, settings, action, done] {
          if (!result->has_value()) {
            post(MessageLevel::Error, (action.type == ActionType::Sculpt ? "sculpt failed: " : "stroke not embedded: ") + *error);
            if (done) done(false);
            return;
          }
          const ActionEmbedding& embedding = **result;
          std::vector<std::unique_ptr<DocumentCommand>> parts;
          if (!(settings == document_.state().settings)) parts.push_back(setSettingsCommand(settings));
          if (newCamera) parts.push_back(setCameraCommand(*newCamera));
          parts.push_back(addActionCommand(embedding.action));
          const std::uint64_t before = document_.revision();
          execute(compoundCommand(action.type == ActionType::Sculpt ? "Sculpt" : "Paint stroke", std::move(parts)));
          if (!embedding.reports.empty()) {
            lastEmbedMs_ = embedding.reports.front().milliseconds;
            if (!embedding.reports.front().anyHit)
              post(MessageLevel::Warning, "the stroke missed the level it was aimed at; it was placed by the fallback depth");
          }
          const bool added = document_.revision() != before;
          if (added && action.type == ActionType::Sculpt) carryStrokes();
          if (done) done(added);
        });
  });
}

void DocumentSession::carryStrokes() {
  // The sculpt is the last action and in the canvas now (execute synced it): the strokes it
  // reaches are embedded again on the worker and join the sculpt's history entry.
  const DocumentState& state = document_.state();
  std::vector<std::size_t> reached =
      strokesReachedBySculpt(state, state.actions.size() - 1, carryMarginWorld(*canvas_, state.actions.back().input.proxy));
  if (reached.empty()) return;
  DocumentState view;  // what the worker reads: the views, the proxies and those strokes
  view.proxies = state.proxies;
  view.cameras = state.cameras;
  view.actions.resize(state.actions.size());
  for (std::size_t a : reached) view.actions[a] = state.actions[a];
  auto carried = std::make_shared<std::vector<CarriedStroke>>();
  const std::uint64_t sculpted = document_.revision();
  startCancellableJob(
      "moving " + std::to_string(reached.size()) + (reached.size() == 1 ? " stroke" : " strokes") + " with the sculpt",
      [this, view = std::move(view), reached = std::move(reached), carried](Interrupter& interrupter) {
        *carried = overcoat::carryStrokes(*canvas_, view, reached, &interrupter);
      },
      [this, carried, sculpted](const JobEnd& end) {
        if (end.cancelled) {
          post(MessageLevel::Warning,
               "cancelled: the sculpt stays, the strokes under it were not moved (Ctrl+Z takes the sculpt back)");
          return;
        }
        if (!end.error.empty()) {
          post(MessageLevel::Error, "the strokes under the sculpt were not moved: " + end.error);
          return;
        }
        // Nothing else can have changed the document meanwhile (tasks wait for the worker),
        // but a sculpt that is no longer the last entry is not amended.
        if (document_.revision() != sculpted) return;
        std::vector<StrokePieces> pieces;
        double largest = 0.0;
        std::size_t moved = 0;
        for (CarriedStroke& c : *carried) {
          largest = std::max(largest, c.moved.maxWorld);
          if (c.moved.maxWorld > 0.0 || c.moved.resplit) ++moved;
          pieces.push_back({c.action, std::move(c.embedded.pieces)});
        }
        try {
          document_.amendLast(replacePiecesCommand(std::move(pieces)));
        } catch (const std::exception& e) {
          post(MessageLevel::Error, std::string("the strokes under the sculpt were not moved: ") + e.what());
          return;
        }
        documentChanged();
        post(MessageLevel::Info, "the sculpt moved " + std::to_string(moved) + (moved == 1 ? " stroke" : " strokes") +
                                     ", the farthest by " + formatWorldUnits(largest) + " world units");
      });
}

void DocumentSession::erase(std::vector<Vec2> pathPixels, double radiusPixels, const Camera& camera) {
  enqueue([this, pathPixels = std::move(pathPixels), radiusPixels, camera] {
    const std::vector<std::size_t> hit = strokesUnderPath(document_.state(), pathPixels, radiusPixels, camera);
    if (hit.empty()) {
      post(MessageLevel::Info, "the eraser touched no stroke");
      return;
    }
    execute(removeActionsCommand(hit));
  });
}

void DocumentSession::pin(std::vector<Vec2> pathPixels, double radiusPixels, const Camera& camera, bool pinned) {
  enqueue([this, pathPixels = std::move(pathPixels), radiusPixels, camera, pinned] {
    std::vector<std::size_t> hit;
    for (std::size_t i : strokesUnderPath(document_.state(), pathPixels, radiusPixels, camera))
      if (document_.state().actions[i].input.pinned != pinned) hit.push_back(i);
    if (hit.empty()) {
      post(MessageLevel::Info, pinned ? "no unpinned stroke was touched" : "no pinned stroke was touched");
      return;
    }
    execute(setPinnedCommand(hit, pinned));
    post(MessageLevel::Info, std::string(pinned ? "pinned " : "unpinned ") + std::to_string(hit.size()) +
                                 (hit.size() == 1 ? " stroke" : " strokes"));
  });
}

void DocumentSession::replaceDocument(Document document, const std::string& origin) {
  document_ = std::move(document);
  const CanvasOptions options = canvas_->options();
  canvas_ = std::make_unique<DocumentCanvas>(options);
  reportedProxyErrors_.clear();
  selectedProxy_.clear();
  documentChanged();
  for (const ScriptProxy& p : document_.state().proxies)
    if (p.missing) post(MessageLevel::Error, "proxy '" + p.name + "': the mesh file " + p.path + " is missing");
  if (!origin.empty()) post(MessageLevel::Info, "opened " + origin);
}

void DocumentSession::saveAs(const std::string& path) { saveDocument(document_, path); }

void DocumentSession::setCanvasMode(FieldMode mode) {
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

void DocumentSession::importProxy(const std::string& path, std::function<void(const std::string& name)> imported) {
  enqueue([this, path, imported] {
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
    post(MessageLevel::Info, "imported proxy '" + name + "' from " + path);
    if (imported) imported(name);
  });
}

void DocumentSession::reembedWithProxies(std::vector<ScriptProxy> proxies, const std::string& name) {
  enqueue([this, proxies = std::move(proxies), name] {
    DocumentState state = document_.state();
    state.proxies = proxies;
    auto actions = std::make_shared<std::vector<DocumentAction>>();
    const CanvasOptions options = canvas_->options();
    const std::string file = document_.path().empty() ? "untitled" : document_.path();
    startCancellableJob(
        "re-embedding every stroke",
        [state = std::move(state), actions, options, file](Interrupter& interrupter) {
          *actions = reembedActions(state, file, options, &interrupter);
        },
        [this, proxies, actions, name](const JobEnd& end) {
          if (end.cancelled) {
            post(MessageLevel::Info, name + ": cancelled, nothing changed");
            return;
          }
          if (!end.error.empty()) {
            post(MessageLevel::Error, "re-embedding failed, nothing changed: " + end.error);
            return;
          }
          execute(replaceCanvasCommand(name, proxies, std::move(*actions)));
          post(MessageLevel::Info, name + ": done");
        });
  });
}

Aabb DocumentSession::contentBounds() const {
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

}  // namespace overcoat::app
