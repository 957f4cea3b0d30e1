#include <catch2/catch.hpp>
#include <filesystem>

#include "render/render_scene.h"
#include "render_fixtures.h"
#include "util/error.h"

using namespace overcoat;
using nlohmann::json;

namespace {

json goodPainting() {
  return json::parse(R"({
    "format": "overcoat-painting", "version": 1,
    "input": {"actions": [{"type": "sculpt", "proxy": "ball"}]},
    "proxies": [{"name": "ball", "file": "meshes/sphere.obj",
                 "transform": [2,0,0,0, 0,2,0,0, 0,0,2,0, 1,0,0,1]}],
    "cameras": [{"name": "front", "eye": [0,0,5], "target": [0,0,0], "up": [0,1,0], "projection": "perspective",
                 "fov_y_deg": 40, "ortho_height": 2.0, "width": 64, "height": 48},
                {"name": "side", "eye": [5,0,0], "target": [0,0,0], "projection": "orthographic",
                 "ortho_height": 3.0, "width": 32, "height": 32}],
    "sculpts": [{"action": 0, "points": [[0,0,1]], "radius": 0.2, "amplitude": 0.05}],
    "strokes": [{"seq": 1, "points": [[0,0,1],[0.1,0,1]], "rays": [[0,0,-2],[0,0,-1]], "width": [0.02, 0.03],
                 "pressure": [1, 0.5], "color": [1, 0.5, 0, 1], "opacity": 0.8,
                 "brush": {"shape": "soft", "width_px": 8, "pressure_opacity": 0.5},
                 "screen_points": [[32, 24], [33, 24]], "tool": "level_set"}]
  })");
}

// The message of the FormatError that parsing `doc` throws, or "" when it does not throw.
std::string errorOf(const json& doc) {
  try {
    parseRenderScene(doc.dump(), "painting.json", "/data");
  } catch (const FormatError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("A painting document loads into cameras, strokes, proxies and sculpts", "[render][scene]") {
  const RenderScene scene = parseRenderScene(goodPainting().dump(), "painting.json", "/data");
  REQUIRE(scene.cameras.size() == 2);
  CHECK(scene.cameras[0].name == "front");
  CHECK(scene.cameras[0].widthPixels == 64);
  CHECK(scene.cameras[1].projection == RenderProjection::Orthographic);
  CHECK(scene.cameras[1].orthoHeight == 3.0);
  CHECK(scene.cameras[1].up == Vec3::UnitY());  // default
  REQUIRE(scene.strokes.size() == 1);
  const RenderStroke& s = scene.strokes[0];
  CHECK(s.seq == 1);
  CHECK(s.size() == 2);
  CHECK(s.raysWorld[0].norm() == Approx(1.0));  // normalised
  CHECK(s.widthWorld[1] == 0.03);
  CHECK(s.pressure[1] == 0.5);
  CHECK(s.brush.shape == BrushShape::RoundSoft);
  CHECK(s.brush.pressureToOpacity == 0.5);
  // "opacity" is the paint module's colour alpha: it replaces color[3], never squares it.
  CHECK(s.opacity == 0.8);
  CHECK(s.color[3] == 1.0);
  REQUIRE(scene.proxies.size() == 1);
  CHECK(scene.proxies[0].resolvedPath == "/data/meshes/sphere.obj");
  CHECK(scene.proxies[0].worldFromMesh(0, 3) == 1.0);  // column-major: translation in the last column
  CHECK(scene.proxies[0].worldFromMesh(0, 0) == 2.0);
  REQUIRE(scene.sculpts.size() == 1);
  CHECK(scene.sculpts[0].proxy == "ball");  // through its input action
  CHECK(scene.findCamera("side") == &scene.cameras[1]);
  CHECK(scene.findCamera("none") == nullptr);
}

TEST_CASE("Bad paintings get an error naming the file, the JSON path and the problem", "[render][scene]") {
  struct Case {
    std::function<void(json&)> spoil;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {[](json& d) { d["format"] = "overcoat-input"; }, {"painting.json", "format", "overcoat-painting"}},
      {[](json& d) { d["version"] = 2; }, {"version", "not supported"}},
      {[](json& d) { d.erase("strokes"); }, {"missing key \"strokes\""}},
      {[](json& d) { d["strokes"][0].erase("rays"); }, {"strokes[0]", "missing key \"rays\""}},
      {[](json& d) { d["strokes"][0]["points"][1] = {1, 2}; }, {"strokes[0].points[1]", "expected 3 numbers"}},
      {[](json& d) { d["strokes"][0]["points"][1][2] = "x"; }, {"strokes[0].points[1][2]", "expected a number, got a string"}},
      {[](json& d) { d["strokes"][0]["width"] = {0.1}; }, {"strokes[0].width", "has 1 widths but the stroke has 2 points"}},
      {[](json& d) { d["strokes"][0]["pressure"] = {1, 1, 1}; }, {"strokes[0].pressure", "3 pressures"}},
      {[](json& d) { d["strokes"][0]["rays"][0] = {0, 0, 0}; }, {"strokes[0].rays[0]", "zero vector"}},
      {[](json& d) { d["strokes"][0]["color"] = {1, 2, 0}; }, {"strokes[0].color[1]", "[0, 1]"}},
      {[](json& d) { d["strokes"][0]["width"][0] = -1; }, {"strokes[0].width[0]"}},
      {[](json& d) { d["strokes"][0]["seq"] = 1.5; }, {"strokes[0].seq", "integer"}},
      {[](json& d) { d["strokes"][0]["brush"]["shape"] = "star"; }, {"strokes[0].brush.shape", "unknown brush shape"}},
      {[](json& d) { d["strokes"][0]["points"] = json::array(); d["strokes"][0]["rays"] = json::array(); },
       {"strokes[0].points", "at least one point"}},
      {[](json& d) { d["cameras"][0]["width"] = 0; }, {"cameras[0].width", "1 to 16384"}},
      {[](json& d) { d["cameras"][0]["height"] = 100000; }, {"cameras[0].height"}},
      {[](json& d) { d["cameras"][0]["fov_y_deg"] = 0; }, {"cameras[0]", "fov_y_deg"}},
      {[](json& d) { d["cameras"][0]["target"] = d["cameras"][0]["eye"]; }, {"cameras[0]", "same point"}},
      {[](json& d) { d["cameras"][0]["projection"] = "fisheye"; }, {"cameras[0].projection"}},
      {[](json& d) { d["cameras"][1]["name"] = "front"; }, {"cameras[1].name", "second camera"}},
      {[](json& d) { d["proxies"][0]["transform"] = {1, 2, 3}; }, {"proxies[0].transform", "16 numbers"}},
      {[](json& d) { d["sculpts"][0]["radius"] = 0; }, {"sculpts[0].radius", "positive"}},
      {[](json& d) { d["sculpts"][0]["proxy"] = "head"; }, {"sculpts[0].proxy", "no proxy named"}},
      {[](json& d) { d["cameras"] = 3; }, {"cameras", "expected an array, got a number"}},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    json doc = goodPainting();
    cases[i].spoil(doc);
    const std::string message = errorOf(doc);
    INFO("case " << i << ": " << message);
    REQUIRE_FALSE(message.empty());
    CHECK(message.find("painting.json") != std::string::npos);
    for (const std::string& part : cases[i].expected) CHECK(message.find(part) != std::string::npos);
  }
}

TEST_CASE("Malformed JSON, NaN and missing files are reported with their place", "[render][scene]") {
  try {
    parseRenderScene("{\n  \"format\": \"overcoat-painting\",\n  \"version\": NaN\n}", "p.json", ".");
    FAIL("NaN accepted");
  } catch (const FormatError& e) {
    CHECK(std::string(e.what()).find("p.json: line 3") != std::string::npos);
    CHECK(std::string(e.what()).find("invalid JSON") != std::string::npos);
  }
  CHECK_THROWS_AS(loadRenderScene("/nonexistent/painting.json"), IoError);
  CHECK_THROWS_WITH(loadRenderScene("/nonexistent/painting.json"), Catch::Contains("no such file"));
  CHECK_THROWS_WITH(loadRenderScene(std::filesystem::temp_directory_path().string()), Catch::Contains("directory"));
}
