// The renderer reads paintings through the paint module (loadPainting): one loader, one set
// of messages. These tests check what the render view takes from a painting and that bad
// paintings still name the file, the JSON path and the problem.

#include <catch2/catch.hpp>
#include <filesystem>

#include "render/render_scene.h"
#include "render_fixtures.h"
#include "util/error.h"

using namespace overcoat;
using nlohmann::json;

namespace {

// Two cameras (a perspective "front", an orthographic "side") and two strokes.
Painting goodPainting() {
  const Camera front = test::testCamera(Vec3(0, 0, 5), 64, 48);
  Camera side = test::testCamera(Vec3(5, 0, 0), 32, 32);
  side.projection = Projection::Orthographic;
  side.orthoHeight = 3.0;
  RenderStroke a = test::paintStroke(front, test::imageLine({20, 24}, {44, 24}, 3), 8.0, Vec4(1, 0.5, 0, 1), 1,
                                     test::sphereHit(Vec3::Zero(), 1.0), BrushShape::RoundSoft);
  a.opacity = 0.8;
  a.pressure[1] = 0.5;
  const RenderStroke b = test::paintStroke(front, test::imageLine({30, 10}, {30, 40}, 4), 4.0, Vec4(0, 0, 1, 1), 2,
                                           test::sphereHit(Vec3::Zero(), 1.0), BrushShape::Bristle);
  Painting painting = test::testPainting({{"front", front}, {"side", side}}, {a, b});
  painting.input.proxies.front().worldFromMesh(0, 3) = 1.0;
  painting.input.proxies.front().path = "/data/canvas.obj";
  PaintingSculpt sculpt;
  sculpt.proxy = "canvas";
  sculpt.pointsWorld = {Vec3(0, 0, 1)};
  sculpt.radius = 0.2;
  sculpt.amplitude = 0.05;
  painting.sculpts = {sculpt};
  return painting;
}

json goodJson() { return paintingToJson(goodPainting(), "/data"); }

// The message of the FormatError that reading `doc` throws, or "" when it does not throw.
std::string errorOf(const json& doc) {
  try {
    parseRenderScene(doc, "painting.json", "/data");
  } catch (const FormatError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("A painting becomes cameras, strokes, proxies and sculpts for the renderer", "[render][scene]") {
  const RenderScene scene = parseRenderScene(goodJson(), "painting.json", "/data");
  CHECK(scene.sourcePath == "painting.json");
  REQUIRE(scene.cameras.size() == 2);
  CHECK(scene.cameras[0].name == "front");
  CHECK(scene.cameras[0].camera.widthPixels == 64);
  CHECK(scene.cameras[1].camera.projection == Projection::Orthographic);
  CHECK(scene.cameras[1].camera.orthoHeight == 3.0);
  CHECK(scene.findCamera("side") == &scene.cameras[1]);
  CHECK(scene.findCamera("none") == nullptr);
  CHECK(scene.cameraNames() == "front, side");
  REQUIRE(scene.strokes.size() == 2);
  const RenderStroke& s = scene.strokes[0];
  CHECK(s.seq == 1);
  CHECK(s.size() == 3);
  CHECK(s.raysWorld[0].norm() == Approx(1.0));
  CHECK(s.pressure[1] == 0.5);
  CHECK(s.brush.shape == BrushShape::RoundSoft);
  CHECK(scene.strokes[1].brush.shape == BrushShape::Bristle);
  CHECK(scene.strokes[1].seq == 2);
  // The brush alpha is the stroke's opacity: it goes to `opacity` once, never squared.
  CHECK(s.opacity == Approx(0.8));
  CHECK(s.color[3] == 1.0);
  CHECK(s.color[1] == 0.5);
  REQUIRE(scene.proxies.size() == 1);
  CHECK(scene.proxies[0].path == "/data/canvas.obj");  // resolved against the painting's folder
  CHECK(scene.proxies[0].worldFromMesh(0, 3) == 1.0);  // column-major: translation in the last column
  CHECK(scene.proxies[0].visible);
  REQUIRE(scene.sculpts.size() == 1);
  CHECK(scene.sculpts[0].proxy == "canvas");
  CHECK(scene.sculpts[0].radius == 0.2);
  // Bounds cover the strokes and the sculpt.
  CHECK(scene.contentBounds().contains(Vec3(0, 0, 1)));
}

TEST_CASE("A hidden proxy stays in the scene, marked hidden", "[render][scene]") {
  Painting painting = goodPainting();
  painting.input.proxies.front().visible = false;
  const RenderScene scene = renderSceneFromPainting(painting, "painting.json");
  REQUIRE(scene.proxies.size() == 1);
  CHECK_FALSE(scene.proxies[0].visible);
}

TEST_CASE("Bad paintings get an error naming the file, the JSON path and the problem", "[render][scene]") {
  struct Case {
    std::function<void(json&)> spoil;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {[](json& d) { d["format"] = "overcoat-input"; }, {"format", "overcoat-painting"}},
      {[](json& d) { d["version"] = 99; }, {"version", "99"}},
      {[](json& d) { d.erase("strokes"); }, {"strokes"}},
      {[](json& d) { d["strokes"][0].erase("rays"); }, {"strokes[0]", "rays"}},
      {[](json& d) { d["strokes"][0]["points"][1] = {1, 2}; }, {"strokes[0].points[1]"}},
      {[](json& d) { d["strokes"][0]["points"][1][2] = "x"; }, {"strokes[0].points[1][2]", "expected a number"}},
      {[](json& d) { d["strokes"][0]["width"] = {0.1}; }, {"strokes[0].width"}},
      {[](json& d) { d["strokes"][0]["pressure"] = {1, 1, 1, 1}; }, {"strokes[0].pressure"}},
      {[](json& d) { d["strokes"][0]["rays"][0] = {0, 0, 0}; }, {"strokes[0].rays[0]", "unit length"}},
      {[](json& d) { d["strokes"][0]["width"][0] = -1; }, {"strokes[0].width[0]"}},
      {[](json& d) { d["strokes"][0]["seq"] = 1.5; }, {"strokes[0].seq", "integer"}},
      {[](json& d) { d["strokes"][0]["brush"]["shape"] = "star"; }, {"strokes[0].brush.shape", "star"}},
      {[](json& d) { d["strokes"][0]["points"] = json::array(); }, {"strokes[0].points"}},
      {[](json& d) { d["cameras"][0]["width"] = 0; }, {"cameras[0].width"}},
      {[](json& d) { d["cameras"][0]["fov_y_deg"] = 0; }, {"cameras[0]", "fov_y_deg"}},
      {[](json& d) { d["cameras"][0]["target"] = d["cameras"][0]["eye"]; }, {"cameras[0]", "same point"}},
      {[](json& d) { d["cameras"][0]["projection"] = "fisheye"; }, {"cameras[0].projection", "fisheye"}},
      {[](json& d) { d["proxies"][0]["transform"] = {1, 2, 3}; }, {"proxies[0].transform", "16"}},
      {[](json& d) { d["sculpts"][0]["radius"] = 0; }, {"sculpts[0].radius"}},
      {[](json& d) { d["sculpts"][0]["proxy"] = "head"; }, {"sculpts[0].proxy", "head"}},
      {[](json& d) { d["strokes"][0]["camera"] = "back"; }, {"strokes[0].camera", "back"}},
      {[](json& d) { d["cameras"] = 3; }, {"cameras", "expected an array"}},
      {[](json& d) { d["strokes"][0]["colour"] = 1; }, {"strokes[0].colour", "unknown key"}},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    json doc = goodJson();
    cases[i].spoil(doc);
    const std::string message = errorOf(doc);
    INFO("case " << i << ": " << message);
    REQUIRE_FALSE(message.empty());
    CHECK(message.find("painting.json") != std::string::npos);
    for (const std::string& part : cases[i].expected) CHECK(message.find(part) != std::string::npos);
  }
}

TEST_CASE("What a painting allows but the renderer cannot draw is a clear error", "[render][scene]") {
  json doc = goodJson();
  doc["cameras"][0]["width"] = 20000;
  doc["input"]["cameras"][0]["width"] = 20000;
  CHECK_THROWS_WITH(parseRenderScene(doc, "painting.json", "/data"),
                    Catch::Contains("painting.json") && Catch::Contains("cameras[0].width") && Catch::Contains("16384"));
}

TEST_CASE("Malformed JSON, NaN and missing files are reported with their place", "[render][scene]") {
  const std::filesystem::path dir = test::scratchFolder("scene_files");
  const std::string bad = (dir / "p.json").string();
  std::ofstream(bad) << "{\n  \"format\": \"overcoat-painting\",\n  \"version\": NaN\n}";
  CHECK_THROWS_AS(loadRenderScene(bad), FormatError);
  CHECK_THROWS_WITH(loadRenderScene(bad), Catch::Contains("p.json") && Catch::Contains("line 3"));
  CHECK_THROWS_AS(loadRenderScene("/nonexistent/painting.json"), IoError);
  CHECK_THROWS_WITH(loadRenderScene("/nonexistent/painting.json"), Catch::Contains("/nonexistent/painting.json"));
  CHECK_THROWS_WITH(loadRenderScene(dir.string()), Catch::Contains("directory"));
  // A good painting on disk loads, its proxy resolved against its own folder.
  const std::string good = (dir / "good.json").string();
  savePainting(goodPainting(), good);
  const RenderScene scene = loadRenderScene(good);
  CHECK(scene.strokes.size() == 2);
  CHECK(scene.sourcePath == good);
  std::filesystem::remove_all(dir);
}
