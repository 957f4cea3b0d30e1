// overcoat-app scripted runs (issue 7), under Xvfb: each case writes an event script, runs
// the app on a sphere proxy, and checks the painting it saved and the real pixels of its
// screenshot against a run without the events.

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "paint/document.h"
#include "paint/document_canvas.h"
#include "paint/painting.h"
#include "run_command.h"

namespace fs = std::filesystem;
using nlohmann::json;
using overcoat::test::CommandResult;
using overcoat::test::runCommand;

namespace {

// The window: the sphere (radius 1, 5 units away, 40 degree fov) is centred at (480, 300)
// with a radius of about 168 pixels, to the right of the 280-pixel side panel.
constexpr int kWidth = 960, kHeight = 600;

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  std::array<int, 3> at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2]};
  }
};

Png readPng(const fs::path& path) {
  Png p;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &p.width, &p.height, &channels, 4);
  REQUIRE(data != nullptr);
  p.rgba.assign(data, data + static_cast<std::size_t>(p.width) * p.height * 4);
  stbi_image_free(data);
  return p;
}

// Pixels in [x0, x1) x [y0, y1) where some channel differs by more than 40.
int differingPixels(const Png& a, const Png& b, int x0, int y0, int x1, int y1) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const auto pa = a.at(x, y), pb = b.at(x, y);
      for (int c = 0; c < 3; ++c)
        if (std::abs(pa[c] - pb[c]) > 40) {
          ++n;
          break;
        }
    }
  return n;
}

class AppRun {
 public:
  explicit AppRun(const std::string& name) : dir_(fs::temp_directory_path() / ("overcoat_app_test_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "state");
    // An input script with the sphere proxy and one camera, no actions: the app replays it
    // into a new document.
    const json script = {
        {"format", "overcoat-input"},
        {"version", 1},
        {"proxies", json::array({{{"name", "ball"}, {"file", std::string(OVERCOAT_DATA_DIR) + "/meshes/sphere.obj"}}})},
        {"cameras", json::array({{{"name", "front"},
                                  {"eye", {0, 0, 5}},
                                  {"target", {0, 0, 0}},
                                  {"up", {0, 1, 0}},
                                  {"projection", "perspective"},
                                  {"fov_y_deg", 40},
                                  {"width", 640},
                                  {"height", 480}}})},
        {"actions", json::array()}};
    std::ofstream(dir_ / "scene.json") << script.dump(2);
  }
  ~AppRun() { fs::remove_all(dir_); }

  fs::path path(const std::string& name) const { return dir_ / name; }

  // Runs the app on `file` (default: the sphere scene) with these events.
  CommandResult run(const json& events, const std::string& extraArgs, const std::string& file = "") {
    const fs::path eventsPath = dir_ / ("events" + std::to_string(runs_++) + ".json");
    std::ofstream(eventsPath) << json{{"events", events}}.dump(1);
    const std::string target = file.empty() ? (dir_ / "scene.json").string() : file;
    const std::string command = "OVERCOAT_APP_STATE_DIR='" + (dir_ / "state").string() + "' timeout 300 '" +
                                OVERCOAT_APP + "' '" + target + "' --size " + std::to_string(kWidth) + "x" +
                                std::to_string(kHeight) + " --play '" + eventsPath.string() + "' " + extraArgs;
    CommandResult r = runCommand(command);
    INFO("command: " << command << "\nstderr:\n" << r.err);
    return r;
  }

 private:
  fs::path dir_;
  int runs_ = 0;
};

json wait(int frames) { return {{"type", "wait"}, {"frames", frames}}; }

// A left-button (or other) drag from (x0, y0) to (x1, y1) in `steps` moves.
void drag(json& events, const std::string& button, double x0, double y0, double x1, double y1, int steps) {
  events.push_back({{"type", "down"}, {"button", button}, {"x", x0}, {"y", y0}});
  for (int i = 1; i <= steps; ++i) {
    const double t = double(i) / steps;
    events.push_back({{"type", "move"}, {"x", x0 + t * (x1 - x0)}, {"y", y0 + t * (y1 - y0)}});
  }
  events.push_back({{"type", "up"}, {"button", button}, {"x", x1}, {"y", y1}});
}

// A blue stroke across the front of the sphere, from (420, 300) to (540, 300).
json strokeEvents() {
  json e = json::array();
  e.push_back({{"type", "brush"}, {"color", {0.1, 0.2, 0.9, 1.0}}, {"width_px", 14}});
  e.push_back({{"type", "tool"}, {"name", "level_set"}, {"level", 0.0}});
  drag(e, "left", 420, 300, 540, 300, 12);
  e.push_back(wait(2));
  return e;
}

overcoat::Painting loadSaved(const fs::path& path) {
  REQUIRE(fs::exists(path));
  return overcoat::loadPainting(path.string());
}

// The exact field of a saved painting's proxy "ball", at its saved transform, sculpts
// included.
class BallField {
 public:
  explicit BallField(const overcoat::Painting& painting) : document_(painting) {
    canvas_.sync(document_.state());
    field_ = canvas_.exactField("ball");
    REQUIRE(field_ != nullptr);
  }
  double operator()(const overcoat::Vec3& p) const { return field_->sample(p).value; }

 private:
  overcoat::Document document_;
  overcoat::DocumentCanvas canvas_;
  const overcoat::ProxyField* field_ = nullptr;
};

}  // namespace

TEST_CASE("a scripted stroke over the proxy is embedded, saved and drawn", "[app]") {
  AppRun app("stroke");
  const CommandResult base = app.run(json::array({wait(2)}), "--screenshot '" + app.path("base.png").string() + "' --quit-after-play");
  REQUIRE(base.exitCode == 0);
  const CommandResult painted = app.run(strokeEvents(), "--screenshot '" + app.path("stroke.png").string() +
                                                            "' --save '" + app.path("stroke.json").string() + "'");
  INFO(painted.err);
  REQUIRE(painted.exitCode == 0);

  const overcoat::Painting painting = loadSaved(app.path("stroke.json"));
  REQUIRE(painting.strokes.size() >= 1);
  // On the level-0 surface of the sphere proxy: the exact field of the saved painting's
  // proxy, not the unit sphere the icosphere approximates.
  const BallField field(painting);
  double worst = 0.0;
  for (const overcoat::PaintingStroke& s : painting.strokes) {
    CHECK(s.proxy == "ball");
    REQUIRE(s.pointsWorld.size() >= 2);
    for (const overcoat::Vec3& p : s.pointsWorld) {
      worst = std::max(worst, std::abs(field(p)));
      CHECK(std::abs(field(p)) < 2e-3);  // the embed tests' bound (measured: 1.5e-3)
      CHECK(std::abs(p.norm() - 1.0) < 0.01);            // the icosphere's faces sag at most 0.0049 in
      CHECK(p.z() > 0.5);                                // its front, facing the camera
    }
    CHECK(s.brush.widthPixels == 14.0);
  }
  INFO("worst |f| " << worst);

  const Png before = readPng(app.path("base.png")), after = readPng(app.path("stroke.png"));
  REQUIRE(before.width == kWidth);
  REQUIRE(before.height == kHeight);
  // Along the stroke the pixels changed; far from it they did not.
  const int along = differingPixels(before, after, 425, 294, 535, 306);
  CHECK(along > 110 * 12 / 2);
  CHECK(differingPixels(before, after, 700, 60, 940, 200) == 0);
  // And the stroke is blue there.
  const auto c = after.at(480, 300);
  CHECK(c[2] > c[0] + 60);
}

TEST_CASE("a brush tip image picked by a brush event paints, saves and draws as its image", "[app]") {
  AppRun app("tip");
  const std::string tip = std::string(OVERCOAT_DATA_DIR) + "/brushes/dry_brush.png";
  const CommandResult round = app.run(strokeEvents(), "--screenshot '" + app.path("round.png").string() + "' --quit-after-play");
  REQUIRE(round.exitCode == 0);
  json events = json::array({{{"type", "brush"}, {"tip", tip}}});
  for (const json& e : strokeEvents()) events.push_back(e);
  const CommandResult tipped = app.run(events, "--screenshot '" + app.path("tip.png").string() + "' --save '" +
                                                   app.path("tip.json").string() + "'");
  INFO(tipped.err);
  REQUIRE(tipped.exitCode == 0);
  const overcoat::Painting painting = loadSaved(app.path("tip.json"));
  REQUIRE(painting.strokes.size() >= 1);
  for (const overcoat::PaintingStroke& s : painting.strokes)
    CHECK(fs::path(s.brush.tip).lexically_normal() == fs::path(tip).lexically_normal());
  CHECK(painting.settings.brush.tip == painting.strokes[0].brush.tip);
  // The dry brush's gaps show along the stroke where the round brush covered everything.
  const Png a = readPng(app.path("round.png")), b = readPng(app.path("tip.png"));
  CHECK(differingPixels(a, b, 425, 290, 535, 310) > 200);

  // Picking a tip and nothing else is a change of the tool settings, saved.
  const json pickOnly = json::array({{{"type", "brush"}, {"tip", tip}}, wait(2)});
  REQUIRE(app.run(pickOnly, "--save '" + app.path("picked.json").string() + "'").exitCode == 0);
  CHECK(fs::path(loadSaved(app.path("picked.json")).settings.brush.tip) == fs::path(tip).lexically_normal());
}

TEST_CASE("Ctrl+Z removes the stroke and Ctrl+Shift+Z restores it", "[app]") {
  AppRun app("undo");
  REQUIRE(app.run(json::array({wait(2)}), "--screenshot '" + app.path("base.png").string() + "' --quit-after-play").exitCode == 0);
  REQUIRE(app.run(strokeEvents(), "--save '" + app.path("stroke.json").string() + "'").exitCode == 0);

  json undo = strokeEvents();
  undo.push_back({{"type", "key"}, {"key", "Z"}, {"mods", {"ctrl"}}});
  undo.push_back(wait(2));
  REQUIRE(app.run(undo, "--screenshot '" + app.path("undo.png").string() + "' --save '" + app.path("undo.json").string() + "'").exitCode == 0);

  json redo = undo;
  redo.push_back({{"type", "key"}, {"key", "Z"}, {"mods", {"ctrl", "shift"}}});
  redo.push_back(wait(2));
  REQUIRE(app.run(redo, "--screenshot '" + app.path("redo.png").string() + "' --save '" + app.path("redo.json").string() + "'").exitCode == 0);

  const overcoat::Painting painted = loadSaved(app.path("stroke.json"));
  const overcoat::Painting undone = loadSaved(app.path("undo.json"));
  const overcoat::Painting redone = loadSaved(app.path("redo.json"));
  REQUIRE(painted.strokes.size() >= 1);
  CHECK(undone.strokes.empty());
  REQUIRE(redone.strokes.size() == painted.strokes.size());
  for (std::size_t i = 0; i < painted.strokes.size(); ++i) {
    REQUIRE(redone.strokes[i].pointsWorld.size() == painted.strokes[i].pointsWorld.size());
    for (std::size_t k = 0; k < painted.strokes[i].pointsWorld.size(); ++k)
      CHECK((redone.strokes[i].pointsWorld[k] - painted.strokes[i].pointsWorld[k]).norm() < 1e-9);
  }

  const Png base = readPng(app.path("base.png")), undoPng = readPng(app.path("undo.png")), redoPng = readPng(app.path("redo.png"));
  CHECK(differingPixels(base, undoPng, 425, 294, 535, 306) < 20);   // the stroke is gone
  CHECK(differingPixels(base, redoPng, 425, 294, 535, 306) > 600);  // and back
}

// In the side panel (960x600 window, the Proxies section open with the one proxy selected):
// drags the first "move" field 30 px right (x + 0.3 at 0.01 per pixel), then clicks
// "Apply + re-embed" and waits for the job.
void moveAndReembed(json& e) {
  drag(e, "left", 37, 450, 67, 450, 10);
  e.push_back(wait(2));
  e.push_back({{"type", "move"}, {"x", 117}, {"y", 519}});
  e.push_back(wait(1));
  e.push_back({{"type", "down"}, {"button", "left"}, {"x", 117}, {"y", 519}});
  e.push_back(wait(1));
  e.push_back({{"type", "up"}, {"button", "left"}, {"x", 117}, {"y", 519}});
  e.push_back(wait(60));
}


TEST_CASE("Apply + re-embed moves the proxy and its strokes, Ctrl+Z takes both back", "[app]") {
  AppRun app("reembed");
  REQUIRE(app.run(strokeEvents(), "--screenshot '" + app.path("stroke.png").string() + "' --save '" +
                                       app.path("stroke.json").string() + "'")
              .exitCode == 0);
  json moved = strokeEvents();
  moveAndReembed(moved);
  const CommandResult r = app.run(moved, "--screenshot '" + app.path("moved.png").string() + "' --save '" +
                                             app.path("moved.json").string() + "'");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(r.err.find("re-embed: done") != std::string::npos);
  json undo = moved;
  undo.push_back({{"type", "key"}, {"key", "Z"}, {"mods", {"ctrl"}}});
  undo.push_back(wait(2));
  REQUIRE(app.run(undo, "--screenshot '" + app.path("undo.png").string() + "' --save '" +
                            app.path("undo.json").string() + "'")
              .exitCode == 0);

  const overcoat::Painting painted = loadSaved(app.path("stroke.json"));
  const overcoat::Painting reembedded = loadSaved(app.path("moved.json"));
  const overcoat::Painting undone = loadSaved(app.path("undo.json"));
  REQUIRE(painted.strokes.size() >= 1);
  REQUIRE(reembedded.strokes.size() == painted.strokes.size());
  REQUIRE(undone.strokes.size() == painted.strokes.size());
  // The proxy moved by 0.3 in x (ImGui's float), and back.
  REQUIRE(reembedded.input.proxies.size() == 1);
  const overcoat::Vec3 shift = reembedded.input.proxies[0].worldFromMesh.topRightCorner<3, 1>();
  CHECK((shift - overcoat::Vec3(0.3, 0, 0)).norm() < 1e-6);
  CHECK(undone.input.proxies[0].worldFromMesh == painted.input.proxies[0].worldFromMesh);
  CHECK(painted.input.proxies[0].worldFromMesh == overcoat::Mat4::Identity());
  const BallField paintedField(painted), movedField(reembedded);

  for (std::size_t i = 0; i < painted.strokes.size(); ++i) {
    const auto& before = painted.strokes[i].pointsWorld;
    const auto& after = reembedded.strokes[i].pointsWorld;
    REQUIRE(after.size() >= 2);
    double offOld = 0.0;
    for (const overcoat::Vec3& p : after) {
      CHECK(std::abs(movedField(p)) < 2e-3);  // on the moved proxy's surface
      offOld = std::max(offOld, std::abs(paintedField(p)));
    }
    CHECK(offOld > 0.05);  // and no longer on the old one
    // Undo gives back the strokes as they were painted.
    REQUIRE(undone.strokes[i].pointsWorld.size() == before.size());
    for (std::size_t k = 0; k < before.size(); ++k) CHECK((undone.strokes[i].pointsWorld[k] - before[k]).norm() < 1e-12);
  }

  // On screen: the sphere moved right (its old right edge is background now, x 652-700 at
  // mid-height is sphere), and after the undo the picture is the painted one again.
  const Png stroke = readPng(app.path("stroke.png")), movedPng = readPng(app.path("moved.png")),
            undoPng = readPng(app.path("undo.png"));
  CHECK(differingPixels(stroke, movedPng, 652, 280, 700, 320) > 48 * 40 / 2);
  CHECK(differingPixels(stroke, undoPng, 300, 100, 700, 500) < 20);
}

TEST_CASE("Cancel in the menu bar stops a re-embed: the proxy and its strokes stay where they were", "[app]") {
  AppRun app("cancel");
  // The sphere scene with 120 overlapping sculpts and 250 strokes across its front, replayed
  // as the app opens it: their re-embed takes about a second in release (each stroke
  // sees the kernels), so Cancel, a few frames after Apply, lands in it.
  json script = json::parse(std::ifstream(app.path("scene.json")));
  for (int i = 0; i < 120; ++i) {
    const double x = 260.0 + 10.0 * (i % 12), y = 180.0 + 12.0 * (i / 12);
    script["actions"].push_back({{"type", "sculpt"}, {"camera", "front"}, {"proxy", "ball"}, {"level", 0.0}, {"height", 0.02},
                                 {"radius", 0.3}, {"points", {{x, y, 1.0}, {x + 10.0, y + 4.0, 1.0}}}});
  }
  for (int i = 0; i < 250; ++i) {
    json points = json::array();
    for (int k = 0; k < 30; ++k) points.push_back({270.0 + 3.5 * k, 180.0 + 0.4 * i, 1.0});
    script["actions"].push_back({{"type", "stroke"}, {"camera", "front"}, {"proxy", "ball"}, {"tool", "level_set"}, {"level", 0.0},
                                 {"brush", {{"color", {0.8, 0.2, 0.1, 1.0}}, {"width_px", 4}, {"shape", "round"}}},
                                 {"points", points}});
  }
  std::ofstream(app.path("many.json")) << script.dump();
  json e = json::array({wait(2)});
  moveAndReembed(e);
  e.erase(e.end() - 1);  // not the wait for the job: Cancel instead
  e.push_back(wait(2));
  // Cancel: at the menu bar's right end, 80 px from the window's edge (app_panels.cpp).
  e.push_back({{"type", "move"}, {"x", kWidth - 60}, {"y", 9}});
  e.push_back(wait(1));
  e.push_back({{"type", "down"}, {"button", "left"}, {"x", kWidth - 60}, {"y", 9}});
  e.push_back(wait(1));
  e.push_back({{"type", "up"}, {"button", "left"}, {"x", kWidth - 60}, {"y", 9}});
  e.push_back(wait(2));
  const CommandResult r = app.run(e, "--save '" + app.path("cancelled.json").string() + "'", app.path("many.json").string());
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(r.err.find("re-embed: cancelled, nothing changed") != std::string::npos);
  CHECK(r.err.find("re-embed: done") == std::string::npos);
  const overcoat::Painting saved = loadSaved(app.path("cancelled.json"));
  REQUIRE(saved.strokes.size() >= 250);
  REQUIRE(saved.input.proxies.size() == 1);
  CHECK(saved.input.proxies[0].worldFromMesh == overcoat::Mat4::Identity());
  // On the sculpted sphere where it was: within what the depth smoothness allows on its bumps
  // (6.5e-3 here), not on the sphere moved by 0.3 (beyond 0.05: the Apply + re-embed test).
  const BallField field(saved);
  double worst = 0.0;
  for (const overcoat::PaintingStroke& stroke : saved.strokes)
    for (const overcoat::Vec3& p : stroke.pointsWorld) worst = std::max(worst, std::abs(field(p)));
  CHECK(worst < 0.02);
}

TEST_CASE("a sculpt stroke raises the proxy preview and the field", "[app]") {
  AppRun app("sculpt");
  REQUIRE(app.run(json::array({wait(2)}), "--screenshot '" + app.path("base.png").string() + "' --quit-after-play").exitCode == 0);
  json e = json::array();
  // 0.36 R: within what one kernel lifts exactly (field/sculpt_kernel.h).
  e.push_back({{"type", "tool"}, {"name", "sculpt"}, {"level", 0.0}, {"height", 0.125}, {"radius", 0.35}});
  // Down the sphere's right side, just inside its silhouette (x about 648).
  drag(e, "left", 625, 250, 625, 350, 10);
  e.push_back(wait(2));
  const CommandResult r = app.run(e, "--screenshot '" + app.path("sculpt.png").string() + "' --save '" + app.path("sculpt.json").string() + "'");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);

  const overcoat::Painting painting = loadSaved(app.path("sculpt.json"));
  REQUIRE(painting.sculpts.size() >= 1);
  CHECK(painting.strokes.empty());
  CHECK(painting.sculpts.front().height == Approx(0.125));
  CHECK(painting.settings.tool == overcoat::PaintTool::Sculpt);

  // The field moved: along the normal through each centreline point the surface rose by
  // the height asked for (found by bisection on the sculpted field).
  overcoat::Document document(painting);
  overcoat::DocumentCanvas canvas;
  canvas.sync(document.state());
  const overcoat::ProxyField* field = canvas.exactField("ball");
  REQUIRE(field != nullptr);
  const overcoat::PaintingSculpt& sculpt = painting.sculpts.front();
  double worst = 0.0;
  for (const overcoat::Vec3& p : sculpt.pointsWorld) {
    const overcoat::Vec3 n = field->sampleProxy(p).gradient.normalized();
    double lo = 0.0, hi = 2.0 * sculpt.height;  // inside at lo, outside at hi
    REQUIRE(field->sample(p + lo * n).value < 0.0);
    REQUIRE(field->sample(p + hi * n).value > 0.0);
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (field->sample(p + mid * n).value < 0.0 ? lo : hi) = mid;
    }
    worst = std::max(worst, std::abs(lo - sculpt.height));
    CHECK(lo == Approx(sculpt.height).margin(1e-3));  // measured: 5.5e-4 at worst (0.4% of the height)
  }
  INFO("worst |raised - height| " << worst);

  // The preview grew past the old silhouette, right of x = 648.
  const Png before = readPng(app.path("base.png")), after = readPng(app.path("sculpt.png"));
  CHECK(differingPixels(before, after, 649, 250, 720, 350) > 300);
}

TEST_CASE("the level of the level set tool shows as a translucent preview around the proxy", "[app]") {
  AppRun app("level");
  const auto levelEvents = [](double level) {
    return json::array({{{"type", "tool"}, {"name", "level_set"}, {"level", level}}, wait(2)});
  };
  REQUIRE(app.run(levelEvents(0.0), "--screenshot '" + app.path("zero.png").string() + "' --quit-after-play").exitCode == 0);
  const CommandResult r = app.run(levelEvents(0.3), "--screenshot '" + app.path("level.png").string() +
                                                         "' --save '" + app.path("level.json").string() + "'");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(loadSaved(app.path("level.json")).settings.level == Approx(0.3));
  const Png zero = readPng(app.path("zero.png")), level = readPng(app.path("level.png"));
  // The sphere's silhouette is at x = 648 on the right (312 on the left); its level-0.3 set
  // (radius 1.3) reaches about 700 (260, under the panel). Between them the preview is new;
  // far away nothing changed, and the preview is translucent (the background shows through).
  CHECK(differingPixels(zero, level, 655, 280, 690, 320) > 35 * 40 * 3 / 4);
  CHECK(differingPixels(zero, level, 290, 280, 305, 320) > 15 * 40 * 3 / 4);  // and on the left
  CHECK(differingPixels(zero, level, 760, 60, 940, 200) == 0);
  const auto before = zero.at(670, 300), after = level.at(670, 300);
  CHECK(after[0] > 120);
  CHECK(after[2] < before[2] - 40);  // orange-tinted: blue drops most
}

TEST_CASE("a middle-button orbit drag changes the view", "[app]") {
  AppRun app("orbit");
  REQUIRE(app.run(strokeEvents(), "--screenshot '" + app.path("stroke.png").string() + "' --quit-after-play").exitCode == 0);
  json e = strokeEvents();
  drag(e, "middle", 700, 300, 800, 300, 10);  // Blender: middle drag orbits, 40 degrees
  e.push_back(wait(2));
  REQUIRE(app.run(e, "--screenshot '" + app.path("orbit.png").string() + "' --quit-after-play").exitCode == 0);
  const Png before = readPng(app.path("stroke.png")), after = readPng(app.path("orbit.png"));
  // The stroke turned away with the sphere.
  CHECK(differingPixels(before, after, 425, 294, 535, 306) > 300);
}

TEST_CASE("opening a missing or bad file shows a message and keeps running", "[app]") {
  AppRun app("badfile");
  std::ofstream(app.path("broken.json")) << "{\"format\": \"overcoat-painting\", ";
  std::ofstream(app.path("wrong.json")) << json{{"format", "something-else"}}.dump();
  for (const std::string name : {"missing.json", "broken.json", "wrong.json"}) {
    const fs::path file = app.path(name);
    const fs::path shot = app.path(name + ".png");
    const CommandResult r = app.run(json::array({wait(3)}), "--screenshot '" + shot.string() + "' --quit-after-play", file.string());
    INFO(name << ":\n" << r.err);
    CHECK(r.exitCode == 0);
    CHECK(r.err.find("cannot open " + file.string()) != std::string::npos);
    CHECK(fs::exists(shot));  // it kept running to the end of the script
  }
}

TEST_CASE("a bad event file is refused before a window opens, naming the place", "[app]") {
  AppRun app("badevents");
  std::ofstream(app.path("bad_events.json")) << json{{"events", {{{"type", "down"}, {"button", "fourth"}, {"x", 1}, {"y", 2}}}}}.dump();
  const CommandResult r = runCommand("'" + std::string(OVERCOAT_APP) + "' --play '" + app.path("bad_events.json").string() + "'");
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("bad_events.json") != std::string::npos);
  CHECK(r.err.find("events[0].button") != std::string::npos);
}

TEST_CASE("twenty strokes on the dense bee demo are all kept, each shown once embedded", "[app][dense]") {
  AppRun app("dense");
  // The bumble bee (6,600 strokes, about 283k splats), painted by the CLI as the demo does.
  const std::string painting = app.path("creature.json").string();
  const CommandResult painted = runCommand(std::string("'") + OVERCOAT_CLI + "' paint '" + OVERCOAT_DATA_DIR +
                                           "/demos/creature/input.json' -o '" + painting + "'");
  REQUIRE(painted.exitCode == 0);
  const std::size_t before = overcoat::loadPainting(painting).strokes.size();

  // Twenty 30-point strokes on rows across the bee, one after the other without pause.
  json events = json::array({{{"type", "tool"}, {"name", "level_set"}, {"level", 0.02}}});
  for (int k = 0; k < 20; ++k) drag(events, "left", 400, 230 + 7 * k, 560, 232 + 7 * k, 29);
  events.push_back(wait(2));
  const CommandResult run = app.run(events, "--save '" + app.path("out.json").string() + "' --stats '" +
                                                app.path("stats.json").string() + "'",
                                    painting);
  REQUIRE(run.exitCode == 0);

  const overcoat::Painting saved = loadSaved(app.path("out.json"));
  std::set<std::size_t> newActions;
  for (const overcoat::PaintingStroke& s : saved.strokes)
    if (s.action >= before) {
      CHECK(s.pointsWorld.size() >= 2);
      newActions.insert(s.action);
    }
  CHECK(newActions.size() == 20);
  CHECK(saved.strokes.size() >= before + 20);

  // --stats: every stroke released was shown embedded.
  json stats;
  std::ifstream(app.path("stats.json")) >> stats;
  REQUIRE(stats.at("strokes").size() == 20);
  for (const json& s : stats.at("strokes")) CHECK(s.at("points").get<int>() == 30);
  CHECK(stats.at("strokes_pending") == 0);
  CHECK(stats.at("splats").get<double>() > 200000);
  for (const char* key : {"frame_ms", "view_frame_ms", "render_ms"})
    for (const char* q : {"median", "p95", "max"}) CHECK(stats.at(key).at(q).is_number());

  // The same session, then a sculpt across the new rows, which moves the strokes under it,
  // then Ctrl+Z: the painting is the one saved without the sculpt, point for point.
  json sculpted = events;
  sculpted.push_back({{"type", "tool"}, {"name", "sculpt"}, {"level", 0.0}, {"height", 0.05}, {"radius", 0.2}});
  drag(sculpted, "left", 420, 300, 540, 300, 12);
  sculpted.push_back(wait(2));
  sculpted.push_back({{"type", "key"}, {"key", "Z"}, {"mods", {"ctrl"}}});
  sculpted.push_back(wait(2));
  const CommandResult undone = app.run(sculpted, "--save '" + app.path("undone.json").string() + "'", painting);
  REQUIRE(undone.exitCode == 0);
  INFO(undone.err);
  CHECK(undone.err.find("the sculpt moved") != std::string::npos);  // it re-embedded strokes
  const overcoat::Painting restored = loadSaved(app.path("undone.json"));
  CHECK(restored.sculpts.empty());
  REQUIRE(restored.strokes.size() == saved.strokes.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < saved.strokes.size(); ++i)
    if (restored.strokes[i].pointsWorld != saved.strokes[i].pointsWorld) ++differing;
  CHECK(differing == 0);
}

TEST_CASE("a --stats file in a missing folder is refused before the window opens", "[app]") {
  const CommandResult r = runCommand(std::string("'") + OVERCOAT_APP + "' --stats /nonexistent/folder/stats.json");
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.err, Catch::Contains("--stats") && Catch::Contains("/nonexistent/folder"));
}
