#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "paint/painting.h"
#include "paint/script_replay.h"
#include "script_files.h"
#include "util/error.h"

using namespace overcoat;

namespace {

InputScript scriptIn(const test::TempFolder& folder, const nlohmann::json& json) {
  const std::string path = folder.file("script.json");
  test::writeJson(path, json);
  return loadInputScript(path);
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace

TEST_CASE("replaying a script gives one painting stroke per piece, in paint order", "[paint][replay]") {
  const test::TempFolder folder("replay");
  const ReplayResult r = replayInputScript(scriptIn(folder, test::validScript()));
  REQUIRE(r.painting.strokes.size() == 2);
  REQUIRE(r.painting.sculpts.size() == 1);
  CHECK(r.painting.strokes[0].action == 0);
  CHECK(r.painting.strokes[1].action == 2);
  CHECK(r.painting.strokes[0].seq < r.painting.strokes[1].seq);
  const PaintingSculpt& sculpt = r.painting.sculpts[0];
  CHECK(sculpt.amplitude > 0.0);
  CHECK(sculpt.radius == 0.2);
  // Every stroke's arrays line up, rays are unit, widths follow pressure and depth.
  const Camera& camera = r.painting.input.cameras[0].camera;
  for (const PaintingStroke& s : r.painting.strokes) {
    REQUIRE(s.rays.size() == s.pointsWorld.size());
    REQUIRE(s.widthWorld.size() == s.pointsWorld.size());
    for (std::size_t i = 0; i < s.pointsWorld.size(); ++i) {
      CHECK(s.rays[i].norm() == Approx(1.0));
      CHECK((camera.project(s.pointsWorld[i]) - s.sPixels[i]).norm() < 1e-6);
      CHECK(s.widthWorld[i] == Approx(s.brush.widthPixels * s.pressure[i] * camera.worldPerPixel(s.pointsWorld[i])));
    }
  }
  REQUIRE(r.report.strokes.size() == 3);
  CHECK(r.report.strokes[1].kind == "sculpt");
}

TEST_CASE("replay is reproducible and a painting reads back as written", "[paint][painting]") {
  const test::TempFolder folder("roundtrip");
  const InputScript script = scriptIn(folder, test::validScript());
  const ReplayResult a = replayInputScript(script);
  const ReplayResult b = replayInputScript(script);
  REQUIRE(a.painting.strokes.size() == b.painting.strokes.size());
  for (std::size_t i = 0; i < a.painting.strokes.size(); ++i)
    CHECK(a.painting.strokes[i].pointsWorld == b.painting.strokes[i].pointsWorld);

  const std::string path = folder.file("painting.json");
  savePainting(a.painting, path);
  const Painting back = loadPainting(path);
  CHECK(back.embedding == "exact");
  REQUIRE(back.strokes.size() == a.painting.strokes.size());
  REQUIRE(back.sculpts.size() == 1);
  CHECK(back.sculpts[0].amplitude == a.painting.sculpts[0].amplitude);
  for (std::size_t i = 0; i < back.strokes.size(); ++i) {
    CHECK(back.strokes[i].pointsWorld == a.painting.strokes[i].pointsWorld);
    CHECK(back.strokes[i].brush.color == a.painting.strokes[i].brush.color);
    CHECK(back.strokes[i].tool.tool == a.painting.strokes[i].tool.tool);
  }
  // Replaying the painting's own input reproduces its strokes.
  const ReplayResult again = replayInputScript(back.input);
  REQUIRE(again.painting.strokes.size() == a.painting.strokes.size());
  for (std::size_t i = 0; i < again.painting.strokes.size(); ++i)
    for (std::size_t k = 0; k < again.painting.strokes[i].pointsWorld.size(); ++k)
      CHECK((again.painting.strokes[i].pointsWorld[k] - a.painting.strokes[i].pointsWorld[k]).norm() < 1e-9);

  // The loader validates like the script loader.
  nlohmann::json j = paintingToJson(a.painting, folder.file(""));
  j["strokes"][1]["rays"].erase(j["strokes"][1]["rays"].begin());
  test::writeJson(path, j);
  try {
    loadPainting(path);
    FAIL("a stroke with a missing ray was accepted");
  } catch (const FormatError& e) {
    CHECK(std::string(e.what()).find("strokes[1].rays") != std::string::npos);
  }
  j = paintingToJson(a.painting, folder.file(""));
  j["strokes"][0]["proxy"] = "cube";
  test::writeJson(path, j);
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("strokes[0].proxy") && Catch::Contains("unknown proxy"));
  j = paintingToJson(a.painting, folder.file(""));
  j["version"] = 7;
  test::writeJson(path, j);
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("version 7 was written by a newer"));
}

TEST_CASE("exact and cached replays agree", "[paint][replay][cache]") {
  const test::TempFolder folder("cached");
  const InputScript script = scriptIn(folder, test::validScript());
  ReplayOptions cachedOptions;
  cachedOptions.mode = FieldMode::Cached;
  const ReplayResult exact = replayInputScript(script);
  const ReplayResult cached = replayInputScript(script, cachedOptions);
  CHECK(cached.painting.embedding == "cached");
  REQUIRE(cached.painting.strokes.size() == exact.painting.strokes.size());
  REQUIRE(cached.report.caches.size() == 1);
  const double voxel = cached.report.caches[0].voxelSize;
  for (const StrokeReport& s : cached.report.strokes) {
    REQUIRE(s.maxErrorVoxels.has_value());
    CHECK(s.polished == (*s.maxErrorVoxels > cached.report.caches[0].toleranceVoxels));
  }
  for (std::size_t i = 0; i < exact.painting.strokes.size(); ++i) {
    const auto& a = exact.painting.strokes[i].pointsWorld;
    const auto& b = cached.painting.strokes[i].pointsWorld;
    REQUIRE(a.size() == b.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, (a[k] - b[k]).norm());
    INFO("stroke " << i << ": exact vs cached differ by up to " << worst / voxel << " voxels");
    CHECK(worst < 0.5 * voxel);
  }
}

TEST_CASE("the brush's pressure settings round-trip, absent keys are the defaults", "[paint][painting]") {
  const test::TempFolder folder("pressure-keys");
  nlohmann::json script = test::validScript();
  script["actions"][0]["brush"]["pressure_to_width"] = 0.25;
  script["actions"][0]["brush"]["pressure_to_opacity"] = 0.75;
  ReplayResult r = replayInputScript(scriptIn(folder, script));
  REQUIRE(r.painting.strokes.size() == 2);
  CHECK(r.painting.input.actions[0].brush.pressureToWidth == 0.25);
  CHECK(r.painting.strokes[0].brush.pressureToWidth == 0.25);
  CHECK(r.painting.strokes[0].brush.pressureToOpacity == 0.75);
  // The hair stroke's brush names neither: the defaults, which are today's behaviour.
  CHECK(r.painting.strokes[1].brush.pressureToWidth == 1.0);
  CHECK(r.painting.strokes[1].brush.pressureToOpacity == 0.0);
  r.painting.settings.brush.pressureToOpacity = 0.5;
  NamedBrush preset;
  preset.name = "faint";
  preset.brush.pressureToWidth = 0.0;
  r.painting.brushes.push_back(preset);

  const std::string path = folder.file("painting.json"), again = folder.file("again.json");
  savePainting(r.painting, path);
  const nlohmann::json j = nlohmann::json::parse(readBytes(path));
  CHECK(j["strokes"][0]["brush"]["pressure_to_width"] == 0.25);
  CHECK(j["strokes"][0]["brush"]["pressure_to_opacity"] == 0.75);
  CHECK(j["input"]["actions"][0]["brush"]["pressure_to_opacity"] == 0.75);
  CHECK(j["settings"]["brush"]["pressure_to_opacity"] == 0.5);
  CHECK(j["brushes"][0]["pressure_to_width"] == 0.0);
  // Defaults are not written, so paintings from before these keys save unchanged.
  CHECK_FALSE(j["strokes"][1]["brush"].contains("pressure_to_width"));
  CHECK_FALSE(j["strokes"][1]["brush"].contains("pressure_to_opacity"));
  CHECK_FALSE(j["settings"]["brush"].contains("pressure_to_width"));

  const Painting back = loadPainting(path);
  CHECK(back.strokes[0].brush == r.painting.strokes[0].brush);
  CHECK(back.strokes[1].brush == r.painting.strokes[1].brush);
  CHECK(back.input.actions[0].brush == r.painting.input.actions[0].brush);
  CHECK(back.settings.brush.pressureToOpacity == 0.5);
  REQUIRE(back.brushes.size() == 1);
  CHECK(back.brushes[0].brush.pressureToWidth == 0.0);
  savePainting(back, again);
  CHECK(readBytes(again) == readBytes(path));  // save, load, save: the same bytes

  // Out of range: refused, naming the key.
  nlohmann::json bad = j;
  bad["strokes"][0]["brush"]["pressure_to_width"] = 1.5;
  test::writeJson(path, bad);
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("strokes[0].brush.pressure_to_width"));
  bad = j;
  bad["settings"]["brush"]["pressure_to_opacity"] = -0.1;
  test::writeJson(path, bad);
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("settings.brush.pressure_to_opacity"));
  // Version 1 had no such keys.
  nlohmann::json v1 = j;
  v1["version"] = 1;
  v1.erase("brushes");
  v1.erase("settings");
  test::writeJson(path, v1);
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("strokes[0].brush.pressure_to_") && Catch::Contains("unknown key"));
  v1["strokes"][0]["brush"].erase("pressure_to_width");
  v1["strokes"][0]["brush"].erase("pressure_to_opacity");
  test::writeJson(path, v1);
  CHECK(loadPainting(path).strokes[0].brush.pressureToWidth == 1.0);
}

TEST_CASE("the painting's depth offset C round-trips, absent, it is the default", "[paint][painting]") {
  const test::TempFolder folder("depth-offset");
  ReplayResult r = replayInputScript(scriptIn(folder, test::validScript()));
  CHECK(r.painting.settings.depthOffsetWorld == kDefaultDepthOffsetWorld);
  const std::string path = folder.file("painting.json");
  savePainting(r.painting, path);
  CHECK_FALSE(nlohmann::json::parse(readBytes(path))["settings"].contains("depth_offset"));

  r.painting.settings.depthOffsetWorld = 0.002;
  savePainting(r.painting, path);
  nlohmann::json j = nlohmann::json::parse(readBytes(path));
  CHECK(j["settings"]["depth_offset"] == 0.002);
  CHECK(loadPainting(path).settings.depthOffsetWorld == 0.002);

  j["settings"]["depth_offset"] = -1;
  test::writeJson(path, j);
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("settings.depth_offset"));
}

TEST_CASE("the painting's splat order round-trips, absent, it is eq. 10's", "[paint][painting]") {
  const test::TempFolder folder("splat-order");
  ReplayResult r = replayInputScript(scriptIn(folder, test::validScript()));
  CHECK(r.painting.settings.splatOrder == SplatOrder::PaintingRay);
  const std::string path = folder.file("painting.json");
  savePainting(r.painting, path);
  CHECK_FALSE(nlohmann::json::parse(readBytes(path))["settings"].contains("splat_order"));

  r.painting.settings.splatOrder = SplatOrder::ViewAxis;
  savePainting(r.painting, path);
  nlohmann::json j = nlohmann::json::parse(readBytes(path));
  CHECK(j["settings"]["splat_order"] == "view_axis");
  CHECK(loadPainting(path).settings.splatOrder == SplatOrder::ViewAxis);

  j["settings"]["splat_order"] = "depth";
  test::writeJson(path, j);
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("settings.splat_order") && Catch::Contains("view_axis"));
}

namespace {

// `j` (a painting's JSON) with its keys in the order savePainting writes them, so that a
// reader takes its actions, sculpts and strokes as they come.
nlohmann::ordered_json inStreamedOrder(const nlohmann::json& j) {
  nlohmann::ordered_json o;
  for (const char* key : {"format", "version", "embedding", "brushes", "settings", "proxies", "cameras"}) o[key] = j[key];
  nlohmann::ordered_json input;
  for (const char* key : {"format", "version", "seed", "proxies", "cameras", "actions"})
    if (j["input"].contains(key)) input[key] = j["input"][key];
  o["input"] = input;
  o["sculpts"] = j["sculpts"];
  o["strokes"] = j["strokes"];
  for (const auto& [key, value] : j.items())
    if (!o.contains(key)) o[key] = value;  // keys a painting does not have, last
  return o;
}

void writeBytesTo(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

template <typename J>
std::string cborOf(const J& j) {
  const std::vector<std::uint8_t> bytes = J::to_cbor(j);
  return {bytes.begin(), bytes.end()};
}

}  // namespace

TEST_CASE("a painting reads the same streamed or whole, as JSON text or CBOR", "[paint][painting]") {
  const test::TempFolder folder("streamed-painting");
  const Painting painting = replayInputScript(scriptIn(folder, test::validScript())).painting;
  const nlohmann::json expected = paintingToJson(painting, folder.file(""));

  // What savePainting writes is paintingToJson's document, as text and as CBOR.
  savePainting(painting, folder.file("streamed.json"));
  savePainting(painting, folder.file("streamed.cbor"));
  CHECK(nlohmann::json::parse(readBytes(folder.file("streamed.json"))) == expected);
  const std::string cbor = readBytes(folder.file("streamed.cbor"));
  CHECK(nlohmann::json::from_cbor(cbor) == expected);
  CHECK(cbor.size() < readBytes(folder.file("streamed.json")).size());
  // nlohmann's own files (keys sorted: the version after the strokes) are read whole.
  test::writeJson(folder.file("sorted.json"), expected);
  writeBytesTo(folder.file("sorted.cbor"), cborOf(expected));
  // A CBOR painting is read whatever its name.
  writeBytesTo(folder.file("named.json"), cbor);
  for (const char* name : {"streamed.json", "streamed.cbor", "sorted.json", "sorted.cbor", "named.json"}) {
    INFO(name);
    const Painting back = loadPainting(folder.file(name));
    CHECK(paintingToJson(back, folder.file("")) == expected);
    CHECK(back.input.actions.size() == painting.input.actions.size());
    for (std::size_t i = 0; i < back.input.actions.size(); ++i)
      CHECK(back.input.actions[i].tool.jitter.seed == painting.input.actions[i].tool.jitter.seed);
  }
  // Saving what was read gives the same bytes.
  savePainting(loadPainting(folder.file("streamed.cbor")), folder.file("again.json"));
  CHECK(readBytes(folder.file("again.json")) == readBytes(folder.file("streamed.json")));
}

TEST_CASE("a streamed painting's errors name the element and the place", "[paint][painting]") {
  const test::TempFolder folder("streamed-painting-errors");
  const Painting painting = replayInputScript(scriptIn(folder, test::validScript())).painting;
  const nlohmann::json good = paintingToJson(painting, folder.file(""));
  const std::string path = folder.file("bad.json"), cborPath = folder.file("bad.cbor");
  const auto refused = [&](const nlohmann::json& j, const std::string& where, const std::string& problem) {
    writeBytesTo(path, inStreamedOrder(j).dump(1));
    CHECK_THROWS_WITH(loadPainting(path), Catch::Contains(path) && Catch::Contains(where) && Catch::Contains(problem));
    writeBytesTo(cborPath, cborOf(inStreamedOrder(j)));
    CHECK_THROWS_WITH(loadPainting(cborPath), Catch::Contains(cborPath) && Catch::Contains(where) && Catch::Contains(problem));
  };
  nlohmann::json j = good;
  j["strokes"][1]["rays"].erase(j["strokes"][1]["rays"].begin());
  refused(j, "strokes[1].rays", "expected an array of");
  j = good;
  j["strokes"][1]["rays"][0] = {0.0, 0.0, 2.0};
  refused(j, "strokes[1].rays[0]", "unit length");
  j = good;
  j["strokes"][0]["action"] = 99;
  refused(j, "strokes[0].action", "no such input action (the input has 3)");
  j = good;
  j["input"]["actions"][2]["proxy"] = "teapot";
  refused(j, "input.actions[2].proxy", "unknown proxy 'teapot'");
  j = good;
  j["sculpts"][0]["radius"] = -1.0;
  refused(j, "sculpts[0].radius", "expected a number in");
  j = good;
  j["version"] = 9;
  refused(j, "version", "version 9 was written by a newer");
  j = good;
  j["format"] = "overcoat-input";
  refused(j, "format", "expected \"overcoat-painting\"");
  j = good;
  j["colour"] = 1;
  refused(j, "colour", "unknown key 'colour'");
  // Two "strokes" arrays: the reader does not add them up.
  std::string text = inStreamedOrder(good).dump(1);
  text.insert(text.rfind('}'), ", \"strokes\": " + good["strokes"].dump());
  writeBytesTo(path, text);
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("the key 'strokes' appears twice in one object"));
  // A wrong key before the strokes is reported before a wrong stroke.
  j = good;
  j["strokes"][0]["rays"] = 1;
  nlohmann::ordered_json early = inStreamedOrder(j);
  nlohmann::ordered_json withKey;
  for (const auto& [key, value] : early.items()) {
    withKey[key] = value;
    if (key == "version") withKey["colour"] = 1;
  }
  writeBytesTo(path, withKey.dump());
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("colour") && Catch::Contains("unknown key"));
  // A painting cut short.
  text = inStreamedOrder(good).dump(1);
  writeBytesTo(path, text.substr(0, text.size() / 2));
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("not valid JSON"));
  const std::string cbor = cborOf(inStreamedOrder(good));
  writeBytesTo(cborPath, cbor.substr(0, cbor.size() / 2));
  CHECK_THROWS_WITH(loadPainting(cborPath), Catch::Contains("not valid CBOR"));
}

TEST_CASE("a painting reads the same whatever the order of its keys", "[paint][painting]") {
  const test::TempFolder folder("painting-key-order");
  const Painting painting = replayInputScript(scriptIn(folder, test::validScript())).painting;
  nlohmann::json expected = paintingToJson(painting, folder.file(""));
  expected["input"]["seed"] = 77;  // a seed of its own, so that where it comes matters
  const Painting seeded = parsePainting(expected, folder.file("x.json"), folder.file(""));
  const nlohmann::json want = paintingToJson(seeded, folder.file(""));
  const nlohmann::ordered_json streamed = inStreamedOrder(expected);
  std::vector<nlohmann::ordered_json> orders;
  // The input's seed after its actions: the actions are taken before the seed is known.
  nlohmann::ordered_json seedLast = streamed;
  nlohmann::ordered_json input;
  for (const auto& [key, value] : streamed["input"].items())
    if (key != "seed") input[key] = value;
  input["seed"] = 77;
  seedLast["input"] = input;
  orders.push_back(seedLast);
  // The strokes before the input (read whole), the sculpts after it (taken).
  nlohmann::ordered_json strokesFirst;
  strokesFirst["strokes"] = streamed["strokes"];
  for (const auto& [key, value] : streamed.items())
    if (key != "strokes") strokesFirst[key] = value;
  orders.push_back(strokesFirst);
  // The version last: nothing can be taken.
  nlohmann::ordered_json versionLast;
  for (const auto& [key, value] : streamed.items())
    if (key != "version") versionLast[key] = value;
  versionLast["version"] = streamed["version"];
  orders.push_back(versionLast);
  for (std::size_t k = 0; k < orders.size(); ++k) {
    INFO("order " << k);
    const std::string path = folder.file("order.json"), cborPath = folder.file("order.cbor");
    writeBytesTo(path, orders[k].dump(1));
    CHECK(paintingToJson(loadPainting(path), folder.file("")) == want);
    writeBytesTo(cborPath, cborOf(orders[k]));
    CHECK(paintingToJson(loadPainting(cborPath), folder.file("")) == want);
  }
}

TEST_CASE("hostile CBOR paintings are refused clearly", "[paint][painting]") {
  const test::TempFolder folder("painting-hostile-cbor");
  const std::string path = folder.file("deep.json");
  // A map of one key whose value is nested a million arrays deep.
  std::string deep = "\xa1\x61\x61";
  deep += std::string(1000000, '\x81');
  deep += '\x01';
  writeBytesTo(path, deep);
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("not valid CBOR: nested deeper than 512 levels"));
  // A byte string where a string belongs.
  nlohmann::json j = {{"format", nlohmann::json::binary({1, 2, 3})}, {"version", 3}};
  writeBytesTo(path, cborOf(j));
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("format") && Catch::Contains("found a byte string"));
  // A repeated key in any object.
  writeBytesTo(path, R"({"format": "overcoat-painting", "version": 3, "version": 2})");
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("line 1") && Catch::Contains("the key 'version' appears twice"));
  // A text string that is not UTF-8 (CBOR's reader does not check; JSON text could not
  // write it back), as a value and as a key: fuzz finding 10.
  const Painting painting = replayInputScript(scriptIn(folder, test::validScript())).painting;
  nlohmann::json named = paintingToJson(painting, folder.file(""));
  named["input"]["cameras"][0]["name"] = std::string("fr\x8a\xc3nt");
  writeBytesTo(path, cborOf(inStreamedOrder(named)));
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains(path) && Catch::Contains("byte ") &&
                                            Catch::Contains("not valid CBOR: a text string that is not UTF-8"));
  nlohmann::json keyed = paintingToJson(painting, folder.file(""));
  keyed["\xed\xa0\x80"] = 1;  // an encoded surrogate
  writeBytesTo(path, cborOf(keyed));
  CHECK_THROWS_WITH(loadPainting(path), Catch::Contains("not valid CBOR: a text string that is not UTF-8"));
  // Well-formed UTF-8 of every length loads.
  nlohmann::json accented = paintingToJson(painting, folder.file(""));
  const std::string camera = accented["input"]["cameras"][0]["name"];
  const std::string name = "vue \xc3\xa9\xe2\x82\xac\xf0\x9f\x8e\xa8";  // é € 🎨
  accented["input"]["cameras"][0]["name"] = name;
  accented["cameras"][0]["name"] = name;
  for (auto& a : accented["input"]["actions"]) a["camera"] = name;
  for (auto& s : accented["strokes"]) s["camera"] = name;
  writeBytesTo(path, cborOf(inStreamedOrder(accented)));
  CHECK(loadPainting(path).input.cameras[0].name == name);
}

TEST_CASE("a painting's coordinates, levels and sizes beyond 1e7 world units are refused", "[paint][painting]") {
  // Beyond what the renderer's floats and the cache's voxels keep: fuzz finding 11, a
  // point at z = 4.4e82 exported as a glTF position of infinity.
  const test::TempFolder folder("painting-huge");
  const Painting painting = replayInputScript(scriptIn(folder, test::validScript())).painting;
  const nlohmann::json good = paintingToJson(painting, folder.file(""));
  REQUIRE(!good["strokes"].empty());
  const std::string path = folder.file("huge.json");
  const auto refused = [&](const nlohmann::json& j, const std::string& where) {
    test::writeJson(path, j);
    CHECK_THROWS_WITH(loadPainting(path), Catch::Contains(path) && Catch::Contains(where) && Catch::Contains("1e+07"));
  };
  nlohmann::json j = good;
  j["strokes"][0]["points"][1][2] = 4.373e82;
  refused(j, "strokes[0].points[1][2]");
  j = good;
  j["strokes"][0]["width"][0] = 2e7;
  refused(j, "strokes[0].width[0]");
  j = good;
  j["settings"]["level"] = -3e7;
  refused(j, "settings.level");
  j = good;
  j["strokes"][0]["points"][1][2] = 9.9e6;  // large, but within
  test::writeJson(path, j);
  CHECK(loadPainting(path).strokes[0].pointsWorld[1].z() == 9.9e6);
}
