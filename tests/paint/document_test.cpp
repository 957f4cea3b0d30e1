// The document model: undo and redo are exact over every command type, save/load/save is
// byte-identical, old and unknown versions, a missing proxy, re-embedding after a move,
// and replay of a saved painting's input.

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "paint/document.h"
#include "paint/document_canvas.h"
#include "paint/document_commands.h"
#include "paint/script_replay.h"
#include "run_command.h"
#include "script_files.h"
#include "util/error.h"

using namespace overcoat;

namespace {

// What a save would write, byte for byte.
std::string bytesOf(const Document& d) { return paintingToJson(d.painting(), "/tmp").dump(1); }

Painting replayed(const test::TempFolder& folder) {
  const std::string path = folder.file("script.json");
  test::writeJson(path, test::validScript());
  return replayInputScript(loadInputScript(path)).painting;
}

Mat4 translation(double x, double y, double z) {
  Mat4 m = Mat4::Identity();
  m(0, 3) = x;
  m(1, 3) = y;
  m(2, 3) = z;
  return m;
}

}  // namespace

TEST_CASE("a document groups strokes and sculpts by action and numbers them back the same", "[paint][document]") {
  const test::TempFolder folder("doc-group");
  const Painting painting = replayed(folder);
  const Document doc(painting);
  REQUIRE(doc.state().actions.size() == 3);
  CHECK(doc.state().actions[0].pieces.size() == 1);
  CHECK(doc.state().actions[1].sculpts.size() == 1);
  CHECK(paintingToJson(doc.painting(), "/tmp").dump() == paintingToJson(painting, "/tmp").dump());
}

TEST_CASE("undo and redo over every command type give back the document byte for byte", "[paint][document]") {
  const test::TempFolder folder("doc-undo");
  Document doc(replayed(folder));
  DocumentCanvas canvas;
  canvas.sync(doc.state());

  // One new stroke and one new sculpt embedded on the live canvas, as the app does.
  ScriptAction stroke = doc.state().actions[0].input;
  for (Vec2& p : stroke.sPixels) p.y() += 30.0;
  ScriptAction sculpt = doc.state().actions[1].input;
  for (Vec2& p : sculpt.sPixels) p.y() += 60.0;

  std::vector<std::string> bytes = {bytesOf(doc)};
  const auto run = [&](std::unique_ptr<DocumentCommand> c) {
    doc.execute(std::move(c));
    canvas.sync(doc.state());
    bytes.push_back(bytesOf(doc));
    CHECK(bytes.back() != bytes[bytes.size() - 2]);  // every command changes the document
  };
  run(addActionCommand(embedAction(canvas, doc.state(), stroke).action));
  run(addActionCommand(embedAction(canvas, doc.state(), sculpt).action));
  run(removeActionsCommand({0, 2}));
  ScriptProxy extra = doc.state().proxies[0];
  extra.name = "second";
  run(addProxyCommand(extra));
  run(setProxyTransformCommand("second", translation(3, 0, 0)));
  run(setProxyVisibleCommand("ball", false));
  ScriptCamera view = doc.state().cameras[0];
  view.name = "side";
  view.camera.eye = Vec3(5, 0, 0);
  run(setCameraCommand(view));
  view.camera.eye = Vec3(4, 1, 0);
  run(setCameraCommand(view));  // replaces the view of that name
  run(removeCameraCommand("side"));
  PaintSettings settings = doc.state().settings;
  settings.tool = PaintTool::Hair;
  settings.brush.color = {0.2, 0.4, 0.6, 0.8};
  run(setSettingsCommand(settings));
  run(setBrushesCommand({{"ink", Brush{{0, 0, 0, 1}, 2.0, "round"}}, {"wash", Brush{{0, 0, 1, 0.3}, 30.0, "soft"}}}));
  run(removeProxyCommand("second"));
  DocumentState moved = doc.state();
  moved.proxies[0].worldFromMesh = translation(0, 0, 0.1);
  run(replaceCanvasCommand("Re-embed", moved.proxies, reembedActions(moved, "doc")));
  run(removeProxyCommand("ball"));  // takes its strokes with it

  const std::size_t n = bytes.size() - 1;
  REQUIRE(doc.undoNames().size() == n);
  for (std::size_t k = n; k-- > 0;) {
    REQUIRE(doc.undo());
    canvas.sync(doc.state());
    REQUIRE(bytesOf(doc) == bytes[k]);
  }
  CHECK(!doc.undo());
  for (std::size_t k = 1; k <= n; ++k) {
    REQUIRE(doc.redo());
    canvas.sync(doc.state());
    REQUIRE(bytesOf(doc) == bytes[k]);
  }
  CHECK(!doc.redo());
}

TEST_CASE("undo restores the canvas: a sculpt undone leaves the field as before", "[paint][document]") {
  const test::TempFolder folder("doc-sculpt-undo");
  Document doc(replayed(folder));
  DocumentCanvas canvas;
  canvas.sync(doc.state());
  ScriptAction sculpt = doc.state().actions[1].input;
  sculpt.heightWorld = 0.1;
  const DocumentAction second = embedAction(canvas, doc.state(), sculpt).action;
  REQUIRE(second.sculpts.size() == 1);
  // Probe on the second sculpt's centreline, where it acts most.
  const Vec3 probe = second.sculpts[0].pointsWorld[1];
  const double before = canvas.exactField("ball")->sample(probe).value;
  doc.execute(addActionCommand(second));
  canvas.sync(doc.state());
  CHECK(canvas.exactField("ball")->sculpts().size() == 2);
  // On its centreline the kernel is C(0) = 1, so f falls by the sculpt's whole amplitude
  // there (measured: from -0.00056 to -0.281).
  const double during = canvas.exactField("ball")->sample(probe).value;
  INFO("f at the probe: " << before << " before, " << during << " with the second sculpt (K "
                          << second.sculpts[0].amplitude << ")");
  CHECK(second.sculpts[0].amplitude > 0.1);
  CHECK(during == Approx(before - second.sculpts[0].amplitude).margin(1e-12));
  doc.undo();
  canvas.sync(doc.state());
  CHECK(canvas.exactField("ball")->sculpts().size() == 1);
  CHECK(canvas.exactField("ball")->sample(probe).value == before);
}

TEST_CASE("syncAppended after an appended action leaves the canvas as a full sync does", "[paint][document]") {
  const test::TempFolder folder("doc-sync-appended");
  Document doc(replayed(folder));
  for (const FieldMode mode : {FieldMode::Exact, FieldMode::Cached}) {
    CAPTURE(mode == FieldMode::Cached);
    CanvasOptions options;
    options.mode = mode;
    DocumentCanvas full(options), appended(options), batched(options);
    DocumentState state = doc.state();
    full.sync(state);
    appended.sync(state);
    batched.sync(state);
    // Append a second sculpt and a hair stroke on new levels, one after the other.
    ScriptAction sculpt = state.actions[1].input;
    sculpt.heightWorld = 0.08;
    sculpt.tool.level = 0.02;
    ScriptAction hair = state.actions[2].input;
    hair.tool.level = 0.01;
    hair.tool.endLevel = 0.25;
    for (const ScriptAction& next : {sculpt, hair}) {
      state.actions.push_back(embedAction(full, state, next).action);
      full.sync(state);
      appended.syncAppended(state);
      const ProxyField& a = *full.exactField("ball");
      const ProxyField& b = *appended.exactField("ball");
      REQUIRE(a.sculpts().size() == b.sculpts().size());
      for (std::size_t i = 0; i < a.sculpts().size(); ++i) {
        CHECK(a.sculpts()[i].pointsWorld == b.sculpts()[i].pointsWorld);
        CHECK(a.sculpts()[i].amplitude == b.sculpts()[i].amplitude);
        CHECK(a.sculpts()[i].radius == b.sculpts()[i].radius);
      }
      for (const Vec3& probe : {Vec3(0.1, 0.5, 0.9), Vec3(-0.3, 0.2, 1.0), Vec3(0.0, 0.0, 1.05)})
        CHECK(a.sample(probe).value == b.sample(probe).value);
      if (mode == FieldMode::Cached) {
        // The levels the full sync adds from the document and its settings are the replay's
        // to add up front; the appended action's own must be there.
        const std::vector<double> levels = appended.cache("ball")->activeLevels();
        for (double l : {next.tool.level, next.tool.crossesLevels() ? next.tool.endLevel : next.tool.level})
          CHECK(std::binary_search(levels.begin(), levels.end(), l));
      }
    }
    CHECK(full.exactField("ball")->sculpts().size() == 2);
    // Both actions at once, as a replay appends strokes without syncing; and once more with
    // nothing appended, which must not add the sculpts again.
    batched.syncAppended(state);
    batched.syncAppended(state);
    appended.syncAppended(state);
    for (const DocumentCanvas* c : {&batched, &appended}) {
      REQUIRE(c->exactField("ball")->sculpts().size() == 2);
      CHECK(c->exactField("ball")->sculpts()[1].pointsWorld == full.exactField("ball")->sculpts()[1].pointsWorld);
      CHECK(c->exactField("ball")->sample(Vec3(0.1, 0.5, 0.9)).value == full.exactField("ball")->sample(Vec3(0.1, 0.5, 0.9)).value);
    }
  }
}

TEST_CASE("modified follows the saved state through undo and redo", "[paint][document]") {
  const test::TempFolder folder("doc-modified");
  Document doc(replayed(folder));
  CHECK(!doc.modified());
  doc.execute(setProxyVisibleCommand("ball", false));
  CHECK(doc.modified());
  saveDocument(doc, folder.file("p.json"));
  CHECK(!doc.modified());
  doc.undo();
  CHECK(doc.modified());
  doc.redo();
  CHECK(!doc.modified());
  CHECK_THROWS_AS(doc.execute(removeCameraCommand("front")), ArgumentError);  // strokes were painted from it
  CHECK_THROWS_AS(doc.execute(removeActionsCommand({99})), ArgumentError);
  CHECK(!doc.modified());  // a refused command changes nothing
  doc.markUnsaved();  // e.g. a recovered autosave
  CHECK(doc.modified());
  doc.markSaved();
  CHECK(!doc.modified());
}

TEST_CASE("save, load, save is byte-identical", "[paint][document]") {
  const test::TempFolder folder("doc-bytes");
  Document doc(replayed(folder));
  doc.execute(setBrushesCommand({{"ink", Brush{{0.1, 0.2, 0.3, 1}, 2.5, "flat"}}}));
  PaintSettings s = doc.state().settings;
  s.tool = PaintTool::Sculpt;
  s.jitter = {0.02, JitterPer::Point, 77};
  doc.execute(setSettingsCommand(s));
  doc.execute(setProxyVisibleCommand("ball", false));
  const std::string a = folder.file("a.json"), b = folder.file("b.json");
  saveDocument(doc, a);
  Document back = loadDocument(a);
  CHECK(back.state().settings == s);
  CHECK(back.state().brushes == doc.state().brushes);
  CHECK(!back.state().proxies[0].visible);
  saveDocument(back, b);
  CHECK(test::slurp(a) == test::slurp(b));
  // Loading never modifies the file it loads.
  const auto stamp = std::filesystem::last_write_time(a);
  loadDocument(a);
  CHECK(std::filesystem::last_write_time(a) == stamp);
}

TEST_CASE("a version 1 painting loads with default settings, newer and older versions are refused",
          "[paint][document]") {
  const test::TempFolder folder("doc-version");
  const std::string path = folder.file("p.json");
  savePainting(replayed(folder), path);
  nlohmann::json j = nlohmann::json::parse(test::slurp(path));
  CHECK(j["version"] == 3);

  // Version 2 (before pinned strokes and sculpts that carry them) reads as it was stored.
  nlohmann::json v2 = j;
  v2["version"] = 2;
  v2["strokes"][0]["points"][0] = {0.25, 0.5, 2.0};  // what an older build stored stays
  test::writeJson(path, v2);
  const Painting second = loadPainting(path);
  CHECK(second.loadedVersion == 2);
  CHECK(second.strokes.size() == 2);
  CHECK(second.strokes[0].pointsWorld[0] == Vec3(0.25, 0.5, 2.0));
  nlohmann::json v2Pin = v2;
  v2Pin["settings"]["tool"] = "pin";
  test::writeJson(path, v2Pin);
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("version 3"));
  nlohmann::json v2Tip = v2;
  v2Tip["strokes"][0]["brush"]["tip"] = "tip.png";
  test::writeJson(path, v2Tip);
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("strokes[0].brush.tip") && Catch::Contains("version 3"));

  nlohmann::json v1 = j;
  v1["version"] = 1;
  v1.erase("brushes");
  v1.erase("settings");
  test::writeJson(path, v1);
  const Painting old = loadPainting(path);
  CHECK(old.loadedVersion == 1);
  CHECK(old.settings == PaintSettings{});
  CHECK(old.strokes.size() == 2);

  nlohmann::json v1WithSettings = j;
  v1WithSettings["version"] = 1;
  test::writeJson(path, v1WithSettings);
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("brushes"));  // version 1 had no brushes

  for (int version : {0, 4}) {
    nlohmann::json bad = j;
    bad["version"] = version;
    test::writeJson(path, bad);
    try {
      loadPainting(path);
      FAIL("version " << version << " loaded");
    } catch (const FormatError& e) {
      const std::string what = e.what();
      CHECK(what.find(path) != std::string::npos);
      CHECK(what.find("version") != std::string::npos);
      CHECK(what.find(version == 4 ? "newer" : "unsupported") != std::string::npos);
    }
  }
}

TEST_CASE("a painting whose proxy file is missing opens with its strokes and the proxy marked", "[paint][document]") {
  const test::TempFolder folder("doc-missing");
  const std::string mesh = folder.file("ball.obj");
  std::filesystem::copy_file(test::dataPath("meshes/sphere.obj"), mesh);
  nlohmann::json script = test::validScript();
  script["proxies"][0]["file"] = "ball.obj";
  test::writeJson(folder.file("script.json"), script);
  const Painting painting = replayInputScript(loadInputScript(folder.file("script.json"))).painting;
  savePainting(painting, folder.file("p.json"));
  std::filesystem::remove(mesh);

  const Document doc = loadDocument(folder.file("p.json"));
  REQUIRE(doc.state().proxies.size() == 1);
  CHECK(doc.state().proxies[0].missing);
  CHECK(doc.painting().strokes.size() == painting.strokes.size());
  DocumentCanvas canvas;
  canvas.sync(doc.state());
  CHECK(canvas.exactField("ball") == nullptr);
  CHECK(canvas.error("ball").find("ball.obj") != std::string::npos);
  CHECK_THROWS_AS(embedAction(canvas, doc.state(), doc.state().actions[0].input), ArgumentError);
}

TEST_CASE("re-embedding after moving a proxy moves its strokes with it", "[paint][document]") {
  const test::TempFolder folder("doc-reembed");
  Document doc(replayed(folder));
  const Vec3 shift(0.0, 0.3, -0.2);  // within what the front camera still sees
  std::vector<ScriptProxy> proxies = doc.state().proxies;
  proxies[0].worldFromMesh = translation(shift.x(), shift.y(), shift.z());
  DocumentState moved = doc.state();
  moved.proxies = proxies;
  const std::vector<DocumentAction> actions = reembedActions(moved, "doc");
  REQUIRE(actions.size() == doc.state().actions.size());

  // Every re-embedded level set point lies on the moved canvas's level.
  DocumentCanvas canvas;
  DocumentState after = moved;
  after.actions = actions;
  canvas.sync(after);
  const DocumentAction& before = doc.state().actions[0];
  const DocumentAction& now = actions[0];
  REQUIRE(now.pieces.size() == 1);
  // The stroke has per-point jitter of 0.01 (script_files.h), which the angle and length
  // terms smooth (stroke_embedder_test): within the jitter plus the level-set tests' 2e-3
  // (measured: 0.0069 at worst).
  REQUIRE(now.input.tool.jitter.amount == 0.01);
  for (const Vec3& p : now.pieces[0].pointsWorld)
    CHECK(std::abs(canvas.exactField("ball")->sample(p).value - now.input.tool.level) <
          now.input.tool.jitter.amount + 2e-3);
  // Points stay on their view rays: seen from the front they move back with the proxy.
  Vec3 meanBefore = Vec3::Zero(), meanNow = Vec3::Zero();
  for (const Vec3& p : before.pieces[0].pointsWorld) meanBefore += p / double(before.pieces[0].pointsWorld.size());
  for (const Vec3& p : now.pieces[0].pointsWorld) meanNow += p / double(now.pieces[0].pointsWorld.size());
  const Vec3 moveWorld = meanNow - meanBefore;
  CHECK(moveWorld.z() < -0.2);
  // The sculpt was re-embedded on the moved proxy's surface and re-measured there.
  REQUIRE(now.input.type == ActionType::Stroke);
  REQUIRE(actions[1].sculpts.size() == 1);
  // A three-point centreline on level 0 (measured: 0.0031 at worst).
  for (const Vec3& p : actions[1].sculpts[0].pointsWorld)
    CHECK(std::abs(canvas.exactField("ball")->sampleProxy(p).value) < 6e-3);
  CHECK(actions[1].sculpts[0].pointsWorld[0].z() < doc.state().actions[1].sculpts[0].pointsWorld[0].z() - 0.1);
}

TEST_CASE("a new document with no proxy and no view saves and opens again", "[paint][document]") {
  const test::TempFolder folder("doc-empty");
  Document doc;
  const std::string a = folder.file("a.json"), b = folder.file("b.json");
  saveDocument(doc, a);
  Document back = loadDocument(a);
  CHECK(back.state().proxies.empty());
  CHECK(back.state().cameras.empty());
  saveDocument(back, b);
  CHECK(test::slurp(a) == test::slurp(b));
}
