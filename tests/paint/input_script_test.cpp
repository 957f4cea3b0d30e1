#include <catch2/catch.hpp>
#include <fstream>

#include "paint/input_script.h"
#include "paint/painting.h"
#include "run_command.h"
#include "script_files.h"
#include "util/error.h"

using namespace overcoat;

namespace {

// Loads `script` from a file and returns the error message (empty when it loaded).
std::string loadError(const test::TempFolder& folder, const nlohmann::json& script) {
  const std::string path = folder.file("script.json");
  test::writeJson(path, script);
  try {
    loadInputScript(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a valid input script loads", "[paint][script]") {
  const test::TempFolder folder("valid");
  const std::string path = folder.file("script.json");
  test::writeJson(path, test::validScript());
  const InputScript s = loadInputScript(path);
  REQUIRE(s.actions.size() == 3);
  CHECK(s.proxies[0].name == "ball");
  CHECK(s.cameras[0].camera.widthPixels == 640);
  CHECK(s.actions[0].tool.jitter.per == JitterPer::Point);
  CHECK(s.actions[0].pressure[2] == 0.8);
  CHECK(s.actions[1].type == ActionType::Sculpt);
  CHECK(s.actions[1].pressure[2] == 1.0);  // [x, y] without pressure
  CHECK(s.actions[2].tool.tool == EmbedTool::Hair);
  CHECK(s.actions[2].tool.endLevel == 0.3);
  CHECK(s.actions[2].brush.shape == "round");
}

TEST_CASE("relative proxy files are resolved against the script's folder", "[paint][script]") {
  const test::TempFolder folder("relative");
  std::filesystem::create_directories(folder.file("meshes"));
  std::filesystem::copy_file(test::dataPath("meshes/sphere.obj"), folder.file("meshes/ball.obj"));
  nlohmann::json script = test::validScript();
  script["proxies"][0]["file"] = "meshes/ball.obj";
  const std::string path = folder.file("script.json");
  test::writeJson(path, script);
  CHECK(loadInputScript(path).proxies[0].path == std::filesystem::path(folder.file("meshes/ball.obj")).lexically_normal().string());
}

TEST_CASE("a brush tip image is resolved against the script's folder, must exist, and saves relative", "[paint][script]") {
  const test::TempFolder folder("tip");
  std::filesystem::create_directories(folder.file("tips"));
  std::filesystem::copy_file(test::dataPath("brushes/chalk.png"), folder.file("tips/chalk.png"));
  nlohmann::json script = test::validScript();
  script["actions"][0]["brush"]["tip"] = "tips/chalk.png";
  const std::string path = folder.file("script.json");
  test::writeJson(path, script);
  const InputScript s = loadInputScript(path);
  const std::string absolute = std::filesystem::path(folder.file("tips/chalk.png")).lexically_normal().string();
  CHECK(s.actions[0].brush.tip == absolute);
  CHECK(s.actions[2].brush.tip.empty());
  // Saved from another folder: relative to it, and read back to the same file.
  std::filesystem::create_directories(folder.file("out"));
  Painting painting;
  painting.input = s;
  savePainting(painting, folder.file("out/p.json"));
  const nlohmann::json saved = nlohmann::json::parse(test::slurp(folder.file("out/p.json")));
  CHECK(saved["input"]["actions"][0]["brush"]["tip"] == "../tips/chalk.png");
  CHECK(loadPainting(folder.file("out/p.json")).input.actions[0].brush.tip == absolute);

  script["actions"][0]["brush"]["tip"] = "tips/none.png";
  const std::string error = loadError(folder, script);
  CHECK(error.find("script.json") != std::string::npos);
  CHECK(error.find("actions[0].brush.tip") != std::string::npos);
  CHECK(error.find("tips/none.png") != std::string::npos);
  script["actions"][0]["brush"]["tip"] = "";
  CHECK(loadError(folder, script).find("empty") != std::string::npos);
}

TEST_CASE("script errors name the file, the JSON path and the problem", "[paint][script]") {
  const test::TempFolder folder("errors");
  const std::string file = folder.file("script.json");
  struct Case {
    const char* what;
    std::function<void(nlohmann::json&)> edit;
    const char* where;
    const char* problem;
  };
  const std::vector<Case> cases = {
      {"unknown key", [](nlohmann::json& j) { j["actions"][0]["brush"]["colour"] = {1, 0, 0, 1}; }, "actions[0].brush.colour",
       "unknown key 'colour'"},
      {"wrong type", [](nlohmann::json& j) { j["actions"][2]["levels"] = "0 0.3"; }, "actions[2].levels", "expected an array"},
      {"missing key", [](nlohmann::json& j) { j["actions"][1].erase("radius"); }, "actions[1]", "missing key 'radius'"},
      {"bad point", [](nlohmann::json& j) { j["actions"][0]["points"][2] = {320, "y", 0.8}; }, "actions[0].points[2][1]",
       "expected a number"},
      {"huge number", [](nlohmann::json& j) { j["actions"][0]["points"][3][0] = 1e300; }, "actions[0].points[3][0]",
       "expected a number in"},
      {"pressure out of range", [](nlohmann::json& j) { j["actions"][0]["points"][1][2] = 1.5; }, "actions[0].points[1][2]",
       "expected a number in [0, 1]"},
      {"unknown camera", [](nlohmann::json& j) { j["actions"][2]["camera"] = "back"; }, "actions[2].camera",
       "unknown camera 'back'"},
      {"unknown proxy", [](nlohmann::json& j) { j["actions"][1]["proxy"] = "cube"; }, "actions[1].proxy", "unknown proxy 'cube'"},
      {"unknown tool", [](nlohmann::json& j) { j["actions"][0]["tool"] = "airbrush"; }, "actions[0].tool", "unknown value 'airbrush'"},
      {"missing mesh file", [](nlohmann::json& j) { j["proxies"][0]["file"] = "nowhere/ball.obj"; }, "proxies[0].file",
       "not found"},
      {"duplicate camera", [](nlohmann::json& j) { j["cameras"].push_back(j["cameras"][0]); }, "cameras[1].name",
       "duplicate camera name"},
      {"degenerate camera", [](nlohmann::json& j) { j["cameras"][0]["target"] = {0, 0, 5}; }, "cameras[0]",
       "eye and target are the same point"},
      {"wrong version", [](nlohmann::json& j) { j["version"] = 2; }, "version", "unsupported version 2"},
      {"wrong format", [](nlohmann::json& j) { j["format"] = "overcoat-painting"; }, "format", "expected \"overcoat-input\""},
      {"level key on hair", [](nlohmann::json& j) { j["actions"][2]["level"] = 0.1; }, "actions[2].level", "unknown key 'level'"},
      {"sculpt too high", [](nlohmann::json& j) { j["actions"][1]["height"] = 0.5; }, "actions[1].height", "below the radius"},
      {"non-affine transform",
       [](nlohmann::json& j) { j["proxies"][0]["transform"] = {1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; },
       "proxies[0].transform", "affine"},
  };
  for (const Case& c : cases) {
    nlohmann::json script = test::validScript();
    c.edit(script);
    const std::string message = loadError(folder, script);
    INFO(c.what << ": " << message);
    CHECK(message.find(file) != std::string::npos);
    CHECK(message.find(std::string(": ") + c.where + ": ") != std::string::npos);
    CHECK(message.find(c.problem) != std::string::npos);
  }

  // Not JSON at all (NaN is no JSON number): the parser's line and column.
  std::ofstream(file) << "{\"format\": \"overcoat-input\",\n \"version\": NaN}";
  try {
    loadInputScript(file);
    FAIL("a NaN was accepted");
  } catch (const FormatError& e) {
    CHECK(std::string(e.what()).find(file) != std::string::npos);
    CHECK(std::string(e.what()).find("line 2") != std::string::npos);
  }
  CHECK_THROWS_AS(loadInputScript(folder.file("missing.json")), IoError);
}
