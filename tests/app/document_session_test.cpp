// The app's document session without a window: strokes embed on the worker and land in the
// document in the order they were asked for, with undo, erase and proxy import.

#include <catch2/catch.hpp>

#include <chrono>
#include <future>
#include <thread>

#include <tbb/global_control.h>

#include "app/document_session.h"
#include "paint/sculpt_carry.h"
#include "embed/embed_fixtures.h"
#include "app_fixtures.h"

using namespace overcoat;
using namespace overcoat::app;

namespace {

#ifdef OVERCOAT_TSAN_BUILD
// TBB's workers are not instrumented: TSan cannot see a parallel_for's join, so what its
// tasks read looks unordered with what the job frees after it (a false report in the first
// runs, a carry's copy of the state). One TBB thread, as in the cache's TSan tests; the UI
// thread and the worker, what this test is about, stay two.
const tbb::global_control serialTbbUnderTsan(tbb::global_control::max_allowed_parallelism, 1);
#endif

const std::string kSphere = std::string(OVERCOAT_DATA_DIR) + "/meshes/sphere.obj";

// test::frontCamera(): the unit sphere seen from 5 units away, centred at (320, 240),
// about 134 pixels across.
using test::frontCamera;

ScriptAction strokeAcross(double yPixels) {
  ScriptAction a;
  a.type = ActionType::Stroke;
  for (int i = 0; i < 12; ++i) {
    a.sPixels.push_back(Vec2(260.0 + 10.0 * i, yPixels));
    a.pressure.push_back(1.0);
  }
  a.brush.widthPixels = 6.0;
  return a;
}

struct Session {
  MessageLog messages;
  DocumentSession session{messages, [] { return 0.0; }};
  bool hasMessage(const std::string& part) const { return test::hasMessage(messages, part); }
};

// Waits for the worker to start the job queued behind the one running (a sculpt's carry).
void pumpUntilCancellable(DocumentSession& session) {
  for (;;) {
    session.pump();
    if (!session.busy() || session.jobCancellable()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

// Waits for the running job to say how far it is: it is past its first step, so a Cancel
// now reaches it while it works (and TSan sees the two threads at once).
void waitForProgress(const DocumentSession& session) {
  while (session.jobCancellable() && session.jobPercent() < 0) std::this_thread::yield();
}

// A sculpt stroke across the sphere's front at y (pixels), height 0.1.
ScriptAction sculptAcross(double yPixels, double radiusWorld) {
  ScriptAction sculpt;
  sculpt.type = ActionType::Sculpt;
  for (int i = 0; i < 5; ++i) {
    sculpt.sPixels.push_back(Vec2(270.0 + 25.0 * i, yPixels));
    sculpt.pressure.push_back(1.0);
  }
  sculpt.heightWorld = 0.1;
  sculpt.radiusWorld = radiusWorld;
  return sculpt;
}

// A stroke of `points` points across the sphere's front at y (pixels).
ScriptAction longStrokeAcross(double yPixels, int points) {
  ScriptAction a;
  a.type = ActionType::Stroke;
  for (int i = 0; i < points; ++i) {
    a.sPixels.push_back(Vec2(262.0 + 116.0 * i / (points - 1), yPixels));
    a.pressure.push_back(1.0);
  }
  a.brush.widthPixels = 6.0;
  return a;
}


}  // namespace

TEST_CASE("The session imports a proxy, embeds strokes on its worker and undoes them in order", "[app][session]") {
  Session s;
  std::string imported;
  s.session.importProxy(kSphere, [&](const std::string& name) { imported = name; });
  s.session.finish();
  REQUIRE(imported == "sphere");
  CHECK(s.session.selectedProxy() == "sphere");
  REQUIRE(s.session.canvas().exactField("sphere") != nullptr);
  const std::uint64_t changesBefore = s.session.changes();

  std::vector<bool> added;
  PaintSettings settings;
  s.session.paint(strokeAcross(240), frontCamera(), settings, [&](bool ok) { added.push_back(ok); });
  // Asked while the stroke embeds (about 30 ms on the worker): it must apply after the
  // stroke, not before.
  s.session.undo();
  s.session.finish();
  REQUIRE(added == std::vector<bool>{true});
  CHECK(s.session.document().state().actions.empty());
  CHECK(s.session.document().canRedo());
  CHECK(s.session.changes() > changesBefore);

  s.session.redo();
  s.session.finish();
  REQUIRE(s.session.document().state().actions.size() == 1);
  const DocumentAction& stroke = s.session.document().state().actions[0];
  REQUIRE_FALSE(stroke.pieces.empty());
  for (const Vec3& p : stroke.pieces[0].pointsWorld) CHECK(p.norm() == Approx(1.0).margin(0.02));  // on the sphere
  CHECK(s.session.document().state().findCamera(stroke.input.camera) != nullptr);

  // A second stroke from the same view reuses its camera; an erase across the first
  // removes it alone.
  s.session.paint(strokeAcross(180), frontCamera(), settings);
  s.session.finish();
  REQUIRE(s.session.document().state().actions.size() == 2);
  CHECK(s.session.document().state().cameras.size() == 1);
  s.session.erase({Vec2(300, 220), Vec2(300, 260)}, 5.0, frontCamera());
  s.session.finish();
  REQUIRE(s.session.document().state().actions.size() == 1);
  CHECK(s.session.document().state().actions[0].input.sPixels[0].y() == 180.0);
}

TEST_CASE("The session refuses what it cannot do with a message, and changes nothing", "[app][session]") {
  Session s;
  s.session.importProxy("/nonexistent/mesh.obj");
  s.session.finish();
  CHECK(s.session.document().state().proxies.empty());
  CHECK(s.hasMessage("/nonexistent/mesh.obj"));

  // A stroke for a proxy the document does not have is refused, not embedded.
  std::vector<bool> added;
  ScriptAction action = strokeAcross(240);
  action.proxy = "nothing";
  s.session.paint(action, frontCamera(), PaintSettings{}, [&](bool ok) { added.push_back(ok); });
  s.session.finish();
  CHECK(added == std::vector<bool>{false});
  CHECK(s.session.document().state().actions.empty());
  CHECK(s.hasMessage("stroke not embedded"));

  s.session.undo();
  s.session.finish();
  CHECK(s.hasMessage("nothing to undo"));
}

TEST_CASE("A sculpt in the session moves the strokes under it, and one undo takes both back", "[app][session]") {
  Session s;
  s.session.importProxy(kSphere);
  s.session.finish();
  PaintSettings settings;
  s.session.paint(strokeAcross(240), frontCamera(), settings);
  s.session.paint(strokeAcross(180), frontCamera(), settings);
  s.session.finish();
  REQUIRE(s.session.document().state().actions.size() == 2);
  const std::string painted = paintingToJson(s.session.document().painting(), "/tmp").dump();
  const std::vector<Vec3> under = s.session.document().state().actions[0].pieces.at(0).pointsWorld;
  const std::vector<Vec3> above = s.session.document().state().actions[1].pieces.at(0).pointsWorld;
  // Pinned: the stroke at y = 180 stays, though the bump reaches it.
  s.session.pin({Vec2(300, 170), Vec2(300, 190)}, 5.0, frontCamera(), true);
  s.session.finish();
  REQUIRE(s.session.document().state().actions[1].input.pinned);
  CHECK(s.hasMessage("pinned 1 stroke"));

  const ScriptAction sculpt = sculptAcross(215.0, 0.45);
  const std::size_t historyBefore = s.session.document().undoNames().size();
  s.session.paint(sculpt, frontCamera(), settings);
  s.session.finish();
  const DocumentState& state = s.session.document().state();
  REQUIRE(state.actions.size() == 3);
  CHECK(s.session.document().undoNames().size() == historyBefore + 1);
  CHECK(s.hasMessage("the sculpt moved 1 stroke"));
  // The carried stroke lies on the sculpted surface: f of the canvas's field about 0.
  REQUIRE(state.actions[0].pieces.size() >= 1);
  CHECK(state.actions[0].pieces[0].pointsWorld != under);
  for (const PaintingStroke& piece : state.actions[0].pieces)
    for (const Vec3& p : piece.pointsWorld) CHECK(std::abs(s.session.canvas().exactField("sphere")->sample(p).value) < 2e-3);
  CHECK(state.actions[1].pieces.at(0).pointsWorld == above);
  // Control: unpinned, the sculpt would have reached it.
  DocumentState unpinned = state;
  unpinned.actions[1].input.pinned = false;
  CHECK(strokesReachedBySculpt(unpinned, 2) == std::vector<std::size_t>{0, 1});

  s.session.undo();  // the sculpt and the move together
  s.session.undo();  // the pin
  s.session.finish();
  CHECK(paintingToJson(s.session.document().painting(), "/tmp").dump() == painted);
  s.session.redo();
  s.session.redo();
  s.session.finish();
  CHECK(s.session.document().state().actions.size() == 3);
  CHECK(s.session.document().state().actions[0].pieces[0].pointsWorld != under);
}


TEST_CASE("Cancel stops a re-embed and a sculpt's carry on the worker, and changes nothing half-way", "[app][session]") {
  // The carry embeds its strokes side by side, and those under way when Cancel comes
  // finish: two at a time at most, so that a machine of many cores does not run all 24 at
  // once.
  const tbb::global_control twoAtOnce(tbb::global_control::max_allowed_parallelism, 2);
  Session s;
  s.session.importProxy(kSphere);
  s.session.finish();
  PaintSettings settings;
  // 24 strokes of 60 points: Cancel, asked as the job starts, lands long before its end.
  for (int i = 0; i < 24; ++i) {
    s.session.paint(longStrokeAcross(185.0 + 5.0 * i, 60), frontCamera(), settings);
    CHECK_FALSE(s.session.jobCancellable());  // one stroke is not a long job
  }
  s.session.finish();
  REQUIRE(s.session.document().state().actions.size() == 24);
  const std::string painted = paintingToJson(s.session.document().painting(), "/tmp").dump();
  const std::size_t history = s.session.document().undoNames().size();

  std::vector<ScriptProxy> moved = s.session.document().state().proxies;
  moved[0].worldFromMesh(0, 3) = 0.2;
  s.session.reembedWithProxies(moved, "Move proxy 'sphere' and re-embed");
  REQUIRE(s.session.jobCancellable());
  waitForProgress(s.session);
  CHECK(s.session.jobPercent() >= 0);
  s.session.cancelJob();
  s.session.finish();
  CHECK(s.hasMessage("re-embed: cancelled, nothing changed"));
  CHECK(paintingToJson(s.session.document().painting(), "/tmp").dump() == painted);
  CHECK(s.session.document().undoNames().size() == history);

  // A sculpt across all of them: its carry is cancelled; the sculpt stays, the strokes do not move.
  s.session.paint(sculptAcross(240.0, 0.8), frontCamera(), settings);
  pumpUntilCancellable(s.session);
  REQUIRE(s.session.jobCancellable());
  waitForProgress(s.session);
  const auto asked = std::chrono::steady_clock::now();
  s.session.cancelJob();
  s.session.finish();
  using Milliseconds = std::chrono::duration<double, std::milli>;
  const double afterCancelMs = Milliseconds(std::chrono::steady_clock::now() - asked).count();
  WARN("the carry ended " << afterCancelMs << " ms after Cancel");
  CHECK(s.hasMessage("the strokes under it were not moved"));
  const DocumentState& state = s.session.document().state();
  REQUIRE(state.actions.size() == 25);
  CHECK(state.actions.back().input.type == ActionType::Sculpt);
  const Painting before = parsePainting(nlohmann::json::parse(painted), "painted", "/tmp");
  for (std::size_t a = 0; a < 24; ++a) CHECK(state.actions[a].pieces.at(0).pointsWorld == before.strokes.at(a).pointsWorld);

  // Control: not cancelled, the same re-embed moves the proxy.
  s.session.reembedWithProxies(moved, "Move proxy 'sphere' and re-embed");
  s.session.finish();
  CHECK(s.hasMessage("re-embed: done"));
  CHECK(s.session.document().state().proxies[0].worldFromMesh(0, 3) == 0.2);
}

TEST_CASE("The worker's interrupter carries Cancel to the job and its progress back, reset for the next job", "[app][session]") {
  BackgroundJob job;
  std::promise<void> go;
  std::shared_future<void> ready = go.get_future().share();
  bool stopped = false;
  REQUIRE(job.start([&](Interrupter& interrupter) {
    ready.wait();  // Cancel is asked before the job's first step
    stopped = interrupter.wasInterrupted(40);
  }));
  CHECK(job.percent() == -1);
  job.cancel();
  go.set_value();
  job.wait();
  REQUIRE(job.finished());
  CHECK(stopped);
  CHECK(job.percent() == 40);
  job.take();
  bool again = true;
  REQUIRE(job.start([&](Interrupter& interrupter) { again = interrupter.wasInterrupted(10); }));
  job.wait();
  CHECK_FALSE(again);  // the next job starts uncancelled
  job.take();
  job.cancel();  // nothing runs: nothing to cancel, and the next job is not stopped by it
  REQUIRE(job.start([&](Interrupter& interrupter) { again = interrupter.wasInterrupted(10); }));
  job.wait();
  CHECK_FALSE(again);
}
