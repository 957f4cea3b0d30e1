// Hostile inputs (issue 9), through the `overcoat` command as a user would meet them. Each
// case is either handled (exit 0, a valid output) or refused: exit 1 (no signal, no CLI11
// crash code), a message naming the file, the place and the problem, and no output file.
// docs/hardening.md lists every case with the message it gets.

#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.h"
#include "test_meshes.h"

using namespace overcoat;
using test::cli;
using test::runCommand;

namespace {

namespace fs = std::filesystem;

// A fresh folder for one test case, removed afterwards.
class Folder {
 public:
  explicit Folder(const std::string& name)
      : path_(fs::temp_directory_path() / ("overcoat-hostile-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(file(name), std::ios::binary) << content;
    return file(name);
  }
  std::string writeJson(const std::string& name, const nlohmann::json& j) const { return write(name, j.dump(1)); }

 private:
  fs::path path_;
};

std::string quote(const std::string& s) { return "'" + s + "'"; }

// A small valid script on the box: a level-set stroke, a hair and a sculpt.
nlohmann::json boxScript(const std::string& meshFile = test::dataPath("meshes/box.obj")) {
  return {{"format", "overcoat-input"},
          {"version", 1},
          {"proxies", {{{"name", "box"}, {"file", meshFile}}}},
          {"cameras",
           {{{"name", "front"}, {"eye", {0.5, 0.8, 6}}, {"target", {0, 0, 0}}, {"up", {0, 1, 0}},
             {"projection", "perspective"}, {"fov_y_deg", 40}, {"width", 640}, {"height", 480}}}},
          {"actions",
           {{{"type", "stroke"}, {"camera", "front"}, {"proxy", "box"}, {"tool", "level_set"}, {"level", 0.0},
             {"brush", {{"color", {1, 0, 0, 1}}, {"width_px", 6}, {"shape", "round"}}},
             {"points", {{280, 240, 1.0}, {300, 236, 0.9}, {320, 234, 0.8}, {340, 236, 0.9}}}},
            {{"type", "stroke"}, {"camera", "front"}, {"proxy", "box"}, {"tool", "hair"}, {"levels", {0.0, 0.3}},
             {"brush", {{"color", {0, 0, 0, 0.5}}, {"width_px", 3}}},
             {"points", {{300, 260, 1}, {305, 262, 1}, {310, 264, 1}, {315, 266, 1}}}},
            {{"type", "sculpt"}, {"camera", "front"}, {"proxy", "box"}, {"level", 0.0}, {"height", 0.05},
             {"radius", 0.3}, {"points", {{300, 250}, {320, 250}, {340, 250}}}}}}};
}

// Refused: exit 1, stderr names the file and each of `phrases`, `output` was not written.
void requireRefused(const std::string& args, const std::string& file, std::initializer_list<const char*> phrases,
                    const std::string& output) {
  const auto r = runCommand(cli() + " " + args);
  INFO("$ overcoat " << args << "\nexit " << r.exitCode << "\nstderr: " << r.err << "\nstdout: " << r.out);
  CHECK(r.exitCode != 0);
  CHECK(r.exitCode < 128);  // no signal
  if (!file.empty()) CHECK(r.err.find(file) != std::string::npos);
  for (const char* p : phrases) CHECK(r.err.find(p) != std::string::npos);
  if (!output.empty()) {
    CHECK_FALSE(fs::exists(output));
    // Nor a temp file beside it.
    for (const auto& e : fs::directory_iterator(fs::path(output).parent_path()))
      CHECK(e.path().filename().string().find(fs::path(output).filename().string() + ".tmp") == std::string::npos);
  }
}

// `overcoat paint SCRIPT -o OUT` refused, naming the script (or `named`) and `phrases`.
void requirePaintRefused(const Folder& f, const std::string& script, std::initializer_list<const char*> phrases,
                         const std::string& named = "") {
  const std::string out = f.file("painting.json");
  requireRefused("paint " + quote(script) + " -o " + quote(out), named.empty() ? script : named, phrases, out);
}

// `overcoat paint SCRIPT -o OUT` succeeds with a painting that reads back; returns it.
nlohmann::json requirePainted(const Folder& f, const std::string& script) {
  const std::string out = f.file("painting.json");
  const auto r = runCommand(cli() + " paint " + quote(script) + " -o " + quote(out));
  INFO("stderr: " << r.err << "\nstdout: " << r.out);
  REQUIRE(r.exitCode == 0);
  REQUIRE(fs::exists(out));
  return nlohmann::json::parse(test::slurp(out));
}

// A script whose only proxy is `meshPath`, for the mesh cases.
std::string scriptOn(const Folder& f, const std::string& meshPath) {
  return f.writeJson("script.json", boxScript(meshPath));
}

std::string binarySTL(std::uint32_t declared, std::size_t triangleBytes) {
  std::string s(80, '\0');
  s.append(reinterpret_cast<const char*>(&declared), 4);
  s.append(triangleBytes, '\0');
  return s;
}

}  // namespace

// ---- meshes ---------------------------------------------------------------------------

TEST_CASE("hostile mesh: an empty file is refused", "[cli][hostile]") {
  const Folder f("empty-mesh");
  for (const char* name : {"empty.obj", "empty.stl", "empty.ply"}) {
    const std::string mesh = f.write(name, "");
    requireRefused("info " + quote(mesh), mesh, {"file is empty"}, "");
    requirePaintRefused(f, scriptOn(f, mesh), {"proxies[0].file", "file is empty"});
  }
}

TEST_CASE("hostile mesh: a file of zero triangles is refused", "[cli][hostile]") {
  const Folder f("no-triangles");
  const std::string obj = f.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  requireRefused("info " + quote(obj), obj, {"contains no triangles"}, "");
  const std::string ply = f.write("none.ply",
                                  "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                  "property float z\nelement face 0\nproperty list uchar int vertex_indices\n"
                                  "end_header\n0 0 0\n1 0 0\n0 1 0\n");
  requireRefused("info " + quote(ply), ply, {}, "");
  requirePaintRefused(f, scriptOn(f, obj), {"proxies[0].file", "contains no triangles"});
}

TEST_CASE("hostile mesh: a truncated binary STL or PLY is refused", "[cli][hostile]") {
  const Folder f("truncated");
  const std::string stl = f.write("cut.stl", binarySTL(12, 3 * 50 + 7));
  requireRefused("info " + quote(stl), stl, {"header", "truncated binary STL", "12 triangles need 684 bytes"}, "");
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n";
  ply.append(5 * 12, '\0');  // five of the eight vertices, no faces
  const std::string plyPath = f.write("cut.ply", ply);
  requireRefused("info " + quote(plyPath), plyPath, {"truncated PLY"}, "");
  requirePaintRefused(f, scriptOn(f, stl), {"proxies[0].file", "truncated binary STL"});
}

TEST_CASE("hostile mesh: NaN or Inf coordinates are refused", "[cli][hostile]") {
  const Folder f("nan-mesh");
  const std::string obj = f.write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  requireRefused("info " + quote(obj), obj, {"line 3", "NaN or infinite"}, "");
  const std::string inf = f.write("inf.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n");
  requireRefused("info " + quote(inf), inf, {"line 2", "NaN or infinite"}, "");
  const std::string stl = f.write("inf.stl",
                                  "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1e999 0 0\n"
                                  "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  requireRefused("info " + quote(stl), stl, {}, "");
  requirePaintRefused(f, scriptOn(f, obj), {"proxies[0].file", "NaN or infinite"});
}

TEST_CASE("hostile mesh: vertex indices out of range are refused", "[cli][hostile]") {
  const Folder f("indices");
  const std::string obj = f.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  requireRefused("info " + quote(obj), obj, {"line 4", "vertex index 9 out of range"}, "");
  const std::string off = f.write("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  requireRefused("info " + quote(off), off, {"line 6", "out of range"}, "");
  const std::string ply = f.write("bad.ply",
                                  "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                  "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n");
  requireRefused("info " + quote(ply), ply, {}, "");
  requirePaintRefused(f, scriptOn(f, obj), {"proxies[0].file", "out of range"});
}

TEST_CASE("hostile mesh: only degenerate triangles: reported by info, refused as a proxy", "[cli][hostile]") {
  const Folder f("degenerate");
  const std::string obj = f.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 1 1 2\n");
  const auto info = runCommand(cli() + " info " + quote(obj));
  CHECK(info.exitCode == 0);  // info is the report: it says so
  CHECK(info.out.find("every triangle is degenerate") != std::string::npos);
  requirePaintRefused(f, scriptOn(f, obj), {"proxies[0].file", "every triangle is degenerate"});
}

TEST_CASE("hostile mesh: a mesh over the import limit is refused before it is read", "[cli][hostile]") {
  const Folder f("huge-mesh");
  // Headers claiming far more than the limit in tiny files: refused at once, no allocation.
  const std::string off = f.write("huge.off", "OFF\n3 30000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const std::string stl = f.write("huge.stl", binarySTL(30000000, 100));
  const std::string ply = f.write("huge.ply",
                                  "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\n"
                                  "property float x\nproperty float y\nproperty float z\nelement face 1000000000\n"
                                  "property list uchar int vertex_indices\nend_header\n" +
                                      std::string(16, '\0'));
  for (const std::string& mesh : {off, stl, ply}) {
    const auto start = std::chrono::steady_clock::now();
    requireRefused("info " + quote(mesh), mesh, {"exceed the limit of"}, "");
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(20));
  }
  requirePaintRefused(f, scriptOn(f, ply), {"proxies[0].file", "exceed the limit of"});
}

TEST_CASE("hostile mesh: a mesh too large for the memory cap gets a message, not an OOM kill", "[cli][hostile]") {
#if defined(__SANITIZE_ADDRESS__)
  // ASan reserves terabytes of shadow address space and cannot start under ulimit -v; the
  // plain build runs this case.
  WARN("skipped under AddressSanitizer");
#else
  const Folder f("memory-cap");
  // 2 GB of address space: the cap is 1 GB for one mesh, about 2 million triangles.
  const std::string off = f.write("big.off", "OFF\n3 5000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const std::string stl = f.write("big.stl", binarySTL(5000000, 100));
  for (const std::string& mesh : {off, stl}) {
    const auto r = runCommand("ulimit -v 2000000 && " + cli() + " info " + quote(mesh));
    INFO("stderr: " << r.err);
    CHECK(r.exitCode == 1);
    CHECK(r.err.find(mesh) != std::string::npos);
    CHECK(r.err.find("5000000") != std::string::npos);
    CHECK(r.err.find("the memory cap") != std::string::npos);
  }
  // Without the cap the same header is only a truncated file.
  const auto plain = runCommand(cli() + " info " + quote(stl));
  CHECK(plain.err.find("truncated binary STL") != std::string::npos);
#endif
}

// ---- input scripts and paintings --------------------------------------------------------

TEST_CASE("hostile script: wrong types are refused with the JSON path", "[cli][hostile]") {
  const Folder f("types");
  nlohmann::json s = boxScript();
  s["cameras"][0]["width"] = "640";
  requirePaintRefused(f, f.writeJson("a.json", s), {"cameras[0].width", "expected a number, found a string"});
  s = boxScript();
  s["actions"][0]["points"][1] = {300, true};
  requirePaintRefused(f, f.writeJson("b.json", s), {"actions[0].points[1][1]", "expected a number, found a boolean"});
  s = boxScript();
  s["actions"] = {{"type", "stroke"}};
  requirePaintRefused(f, f.writeJson("c.json", s), {"actions", "expected an array, found an object"});
  requirePaintRefused(f, f.write("d.json", "[1, 2, 3]"), {"(document)", "expected an object, found an array"});
}

TEST_CASE("hostile script: missing keys are refused naming the key", "[cli][hostile]") {
  const Folder f("missing");
  nlohmann::json s = boxScript();
  s.erase("cameras");
  requirePaintRefused(f, f.writeJson("a.json", s), {"missing key 'cameras'"});
  s = boxScript();
  s["actions"][0].erase("brush");
  requirePaintRefused(f, f.writeJson("b.json", s), {"actions[0]", "missing key 'brush'"});
}

TEST_CASE("hostile script: unknown tools, keys, camera and proxy names are refused", "[cli][hostile]") {
  const Folder f("unknown");
  nlohmann::json s = boxScript();
  s["actions"][0]["tool"] = "spray";
  requirePaintRefused(f, f.writeJson("a.json", s), {"actions[0].tool", "unknown value 'spray'"});
  s = boxScript();
  s["actions"][1]["camera"] = "back";
  requirePaintRefused(f, f.writeJson("b.json", s), {"actions[1].camera", "unknown camera 'back'"});
  s = boxScript();
  s["actions"][2]["proxy"] = "teapot";
  requirePaintRefused(f, f.writeJson("c.json", s), {"actions[2].proxy", "unknown proxy 'teapot'"});
  s = boxScript();
  s["actions"][0]["colour"] = {1, 0, 0};
  requirePaintRefused(f, f.writeJson("d.json", s), {"actions[0].colour", "unknown key 'colour'"});
}

TEST_CASE("hostile script: NaN or Inf numbers are refused", "[cli][hostile]") {
  const Folder f("nan-script");
  const std::string text = boxScript().dump(1);
  // JSON has no NaN: a literal is malformed JSON, an overflowing number is infinite.
  std::string nan = text;
  nan.replace(nan.find("640"), 3, "NaN");
  requirePaintRefused(f, f.write("a.json", nan), {"not valid JSON", "line"});
  std::string inf = text;
  inf.replace(inf.find("640"), 3, "-1e999");
  requirePaintRefused(f, f.write("b.json", inf), {"line ", "column ", "the number -1e999 is beyond"});
}

TEST_CASE("hostile script: a stroke of 0 points is refused, one of 1 point paints a dab", "[cli][hostile]") {
  const Folder f("short");
  nlohmann::json s = boxScript();
  s["actions"][0]["points"] = nlohmann::json::array();
  requirePaintRefused(f, f.writeJson("a.json", s), {"actions[0].points", "expected an array of 1 to 100000 elements, found 0"});
  s = boxScript();
  s["actions"] = {s["actions"][0]};
  s["actions"][0]["points"] = {{310, 236, 1.0}};
  const nlohmann::json painting = requirePainted(f, f.writeJson("b.json", s));
  REQUIRE(painting["strokes"].size() == 1);
  CHECK(painting["strokes"][0]["points"].size() == 1);
}

TEST_CASE("hostile script: a stroke of a million points is refused by the point limit, quickly", "[cli][hostile]") {
  const Folder f("million");
  nlohmann::json s = boxScript();
  nlohmann::json points = nlohmann::json::array();
  for (int i = 0; i < 1000000; ++i) points.push_back({280 + 60.0 * i / 1e6, 240, 1});
  s["actions"][0]["points"] = std::move(points);
  const std::string script = f.write("a.json", s.dump());
  const auto start = std::chrono::steady_clock::now();
  requirePaintRefused(f, script, {"actions[0].points", "expected an array of 1 to 100000 elements, found 1000000"});
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(120));
}

TEST_CASE("hostile script: duplicate consecutive points paint", "[cli][hostile]") {
  const Folder f("duplicates");
  nlohmann::json s = boxScript();
  s["actions"][0]["points"] = {{300, 240, 1}, {300, 240, 1}, {300, 240, 1}, {320, 240, 1}, {320, 240, 1}};
  s["actions"][1]["points"] = {{300, 260, 1}, {300, 260, 1}, {310, 264, 1}, {310, 264, 1}};
  const nlohmann::json painting = requirePainted(f, f.writeJson("a.json", s));
  REQUIRE(painting["strokes"].size() >= 2);
  for (const auto& stroke : painting["strokes"])
    for (const auto& p : stroke["points"])
      for (const auto& x : p) CHECK(std::isfinite(x.get<double>()));
}

TEST_CASE("hostile script: negative or zero widths, radii and sizes are refused", "[cli][hostile]") {
  const Folder f("negative");
  nlohmann::json s = boxScript();
  s["actions"][0]["brush"]["width_px"] = -2;
  requirePaintRefused(f, f.writeJson("a.json", s), {"actions[0].brush.width_px", "expected a number in [0, 100000], found -2"});
  s = boxScript();
  s["actions"][2]["radius"] = 0;
  requirePaintRefused(f, f.writeJson("b.json", s), {"actions[2].radius", "found 0"});
  s = boxScript();
  s["cameras"][0]["height"] = 0;
  requirePaintRefused(f, f.writeJson("c.json", s), {"cameras[0].height", "expected an integer in [1, 65536], found 0"});
  s = boxScript();
  s["cameras"][0]["fov_y_deg"] = -40;
  requirePaintRefused(f, f.writeJson("d.json", s), {"cameras[0].fov_y_deg", "found -40"});
}

TEST_CASE("hostile script: a zero brush width paints (an invisible stroke is still a stroke)", "[cli][hostile]") {
  const Folder f("zero-width");
  nlohmann::json s = boxScript();
  s["actions"][0]["brush"]["width_px"] = 0;
  const nlohmann::json painting = requirePainted(f, f.writeJson("a.json", s));
  CHECK(painting["strokes"][0]["width"][0] == 0.0);
}

TEST_CASE("hostile script: absurd camera sizes are refused", "[cli][hostile]") {
  const Folder f("camera-size");
  nlohmann::json s = boxScript();
  s["cameras"][0]["width"] = 1000000000;
  requirePaintRefused(f, f.writeJson("a.json", s), {"cameras[0].width", "expected an integer in [1, 65536]"});
  s = boxScript();
  s["cameras"][0]["height"] = 480.5;
  requirePaintRefused(f, f.writeJson("b.json", s), {"cameras[0].height", "expected an integer"});
}

TEST_CASE("hostile script: deeply nested JSON is refused without a stack overflow", "[cli][hostile]") {
  const Folder f("nested");
  const std::size_t depth = 1000000;
  const std::string deep = std::string(depth, '[') + std::string(depth, ']');
  requirePaintRefused(f, f.write("a.json", deep), {"(document)", "expected an object, found an array"});
  const std::string inside = "{\"format\":\"overcoat-input\",\"version\":1,\"proxies\":" + deep + "}";
  requirePaintRefused(f, f.write("b.json", inside), {"proxies[0]", "expected an object, found an array"});
  const std::string painting = "{\"format\":\"overcoat-painting\",\"version\":1,\"embedding\":" + deep + "}";
  const std::string paintingFile = f.write("c.json", painting);
  requireRefused("render " + quote(paintingFile) + " -o " + quote(f.file("c.png")), paintingFile,
                 {"embedding", "expected a string, found an array"}, f.file("c.png"));
  const std::string unclosed = f.write("d.json", std::string(depth, '{'));
  requirePaintRefused(f, unclosed, {"not valid JSON"});
}

TEST_CASE("hostile script: a directory or a device given as the script is refused", "[cli][hostile]") {
  const Folder f("device");
  const fs::path dir = f.file("folder.json");
  fs::create_directories(dir);
  requirePaintRefused(f, dir.string(), {"is a directory"});
  requirePaintRefused(f, "/dev/zero", {"is not a regular file"});
  requireRefused("render /dev/zero -o " + quote(f.file("z.png")), "/dev/zero", {"is not a regular file"}, f.file("z.png"));
  // As a mesh: the proxy file and `info`.
  requireRefused("info /dev/zero", "/dev/zero", {"is not a regular file"}, "");
  requireRefused("info " + quote(dir.string()), dir.string(), {"is a directory"}, "");
  requirePaintRefused(f, scriptOn(f, "/dev/zero"), {"proxies[0].file", "/dev/zero"});
  // As the output: a directory is refused before anything is written.
  const auto r = runCommand(cli() + " paint " + quote(scriptOn(f, test::dataPath("meshes/box.obj"))) + " -o " +
                            quote(dir.string()));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("is a directory") != std::string::npos);
  CHECK(fs::is_directory(dir));
}

TEST_CASE("hostile script: a path to a missing proxy is refused", "[cli][hostile]") {
  const Folder f("missing-proxy");
  nlohmann::json s = boxScript("no/such/mesh.obj");
  requirePaintRefused(f, f.writeJson("a.json", s), {"proxies[0].file", "mesh file 'no/such/mesh.obj' not found"});
}

TEST_CASE("hostile painting: wrong types, non-finite numbers and mismatched arrays are refused by render",
          "[cli][hostile]") {
  const Folder f("painting");
  const std::string script = f.writeJson("s.json", boxScript());
  const std::string good = f.file("good.json");
  REQUIRE(runCommand(cli() + " paint " + quote(script) + " -o " + quote(good)).exitCode == 0);
  const nlohmann::json painting = nlohmann::json::parse(test::slurp(good));
  const std::string png = f.file("out.png");
  const auto refused = [&](const nlohmann::json& p, std::initializer_list<const char*> phrases) {
    const std::string file = f.write("bad.json", p.dump());
    requireRefused("render " + quote(file) + " -o " + quote(png), file, phrases, png);
  };
  nlohmann::json p = painting;
  p["strokes"][0]["seq"] = "one";
  refused(p, {"strokes[0].seq", "expected a number, found a string"});
  p = painting;
  p["strokes"][0]["width"].push_back(1.0);
  refused(p, {"strokes[0].width", "expected an array of"});
  p = painting;
  p.erase("strokes");
  refused(p, {"missing key 'strokes'"});
  p = painting;
  p["strokes"][0]["camera"] = "nowhere";
  refused(p, {"strokes[0].camera", "unknown camera 'nowhere'"});
  p = painting;
  p["version"] = 99;
  refused(p, {"version", "version 99"});
  std::string text = painting.dump();
  const auto at = text.find("\"radius\":") + 9;
  text.replace(at, text.find_first_of(",}", at) - at, "1e999");
  const std::string file = f.write("inf.json", text);
  requireRefused("render " + quote(file) + " -o " + quote(png), file, {"line 1, column", "the number 1e999 is beyond"}, png);
}

TEST_CASE("hostile render: absurd image sizes are refused before rendering", "[cli][hostile]") {
  const Folder f("image-size");
  const std::string script = f.writeJson("s.json", boxScript());
  const std::string painting = f.file("p.json");
  REQUIRE(runCommand(cli() + " paint " + quote(script) + " -o " + quote(painting)).exitCode == 0);
  const std::string png = f.file("out.png");
  const std::string render = "render " + quote(painting) + " -o " + quote(png);
  requireRefused(render + " --size 100000x100000", "", {"--size", "too large"}, png);
  requireRefused(render + " --size 0x480", "", {"--size"}, png);
  requireRefused(render + " --size -640x480", "", {"--size"}, png);
  // A painting camera larger than a render may be: the still is refused, or made at a size it can be.
  nlohmann::json p = nlohmann::json::parse(test::slurp(painting));
  for (auto* cams : {&p["cameras"], &p["input"]["cameras"]}) (*cams)[0]["width"] = 65536, (*cams)[0]["height"] = 65536;
  const std::string big = f.write("big.json", p.dump());
  requireRefused("render " + quote(big) + " -o " + quote(png), big, {"cameras[0].width", "at most 16384"}, png);
}

TEST_CASE("hostile flags: unparsable values and out-of-range sizes and ranges are refused", "[cli][hostile]") {
  const Folder f("flags");
  const std::string script = f.writeJson("s.json", boxScript());
  const std::string painting = f.file("p.json");
  REQUIRE(runCommand(cli() + " paint " + quote(script) + " -o " + quote(painting)).exitCode == 0);
  const std::string png = f.file("out.png");
  const std::string render = "render " + quote(painting) + " -o " + quote(png);
  requireRefused(render + " --size big", "", {"--size"}, png);
  requireRefused(render + " --orbit north,up", "", {"--orbit"}, png);
  requireRefused(render + " --orbit 0,95", "", {"--orbit"}, png);
  requireRefused(render + " --background 2,0,0", "", {"--background"}, png);
  requireRefused(render + " --depth-offset -1", "", {"--depth-offset"}, png);
  requireRefused(render + " --depth-offset nan", "", {"--depth-offset"}, png);
  const std::string frames = f.file("frames");
  const std::string turntable = "turntable " + quote(painting) + " -o " + quote(frames);
  requireRefused(turntable + " --frames many", "", {"--frames"}, frames);
  requireRefused(turntable + " --frames 0", "", {"--frames"}, frames);
  requireRefused(turntable + " --frames 10000000", "", {"--frames"}, frames);
  requireRefused(turntable + " --frames 10 --range 5:2", "", {"--range"}, frames);
  requireRefused(turntable + " --frames 10 --range 0:11", "", {"--range"}, frames);
  requireRefused(turntable + " --elevation 200", "", {"--elevation"}, frames);
  const std::string box = test::dataPath("meshes/box.obj");
  requireRefused("compare " + quote(box) + " --voxel 0", "", {"--voxel"}, "");
  requireRefused("compare " + quote(box) + " --voxel x", "", {"--voxel"}, "");
  requireRefused("compare " + quote(box) + " --samples -5", "", {"--samples"}, "");
  requireRefused("export-field " + quote(box) + " -o " + quote(f.file("a.vdb")) + " --band -1", "", {"--band"},
                 f.file("a.vdb"));
  requireRefused("paint " + quote(script) + " -o " + quote(f.file("q.json")) + " --exact --cached", "", {"excludes"},
                 f.file("q.json"));
}

TEST_CASE("hostile inputs: loading never modifies the file it loads", "[cli][hostile]") {
  const Folder f("read-only");
  const std::string mesh = f.file("box.obj");
  fs::copy_file(test::dataPath("meshes/box.obj"), mesh);
  const std::string script = f.writeJson("s.json", boxScript(mesh));
  const std::string painting = f.file("p.json");
  REQUIRE(runCommand(cli() + " paint " + quote(script) + " -o " + quote(painting)).exitCode == 0);
  const std::string bad = f.write("bad.json", "{\"format\": \"overcoat-painting\", \"version\": 1");

  struct Snapshot {
    std::string bytes;
    fs::file_time_type time;
    mode_t mode = 0;
  };
  const auto snapshot = [](const std::string& path) {
    struct stat st {};
    ::stat(path.c_str(), &st);
    return Snapshot{test::slurp(path), fs::last_write_time(path), st.st_mode};
  };
  const std::vector<std::string> files = {mesh, script, painting, bad};
  std::vector<Snapshot> before;
  for (const std::string& file : files) before.push_back(snapshot(file));
  const auto folderBefore = std::distance(fs::directory_iterator(f.file("")), fs::directory_iterator());

  // Every command that reads these files, the failing ones included.
  CHECK(runCommand(cli() + " info " + quote(mesh)).exitCode == 0);
  CHECK(runCommand(cli() + " paint " + quote(script) + " -o " + quote(f.file("p2.json"))).exitCode == 0);
  CHECK(runCommand(cli() + " field " + quote(painting) + " --points /dev/null").exitCode == 0);
  CHECK(runCommand(cli() + " render " + quote(bad) + " -o " + quote(f.file("x.png"))).exitCode != 0);
  // Painting over the painting it read from replaces it atomically; its input is untouched.
  CHECK(runCommand(cli() + " paint " + quote(script) + " -o " + quote(f.file("p2.json"))).exitCode == 0);

  for (std::size_t i = 0; i < files.size(); ++i) {
    INFO(files[i]);
    const Snapshot after = snapshot(files[i]);
    CHECK(after.bytes == before[i].bytes);
    CHECK(after.time == before[i].time);
    CHECK(after.mode == before[i].mode);
  }
  // The only new file is the painting written (no temp files, no lock files left behind).
  CHECK(std::distance(fs::directory_iterator(f.file("")), fs::directory_iterator()) == folderBefore + 1);
}

TEST_CASE("hostile mesh: a PLY header without end_header is refused, not read forever", "[cli][hostile]") {
  // Fuzz finding (fuzz_mesh_import): assimp 5.2 never returns on this file.
  const Folder f("ply-header");
  const std::string ply = f.write("open.ply", std::string("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                                          "property float y\nproperty float z\nelement face 1\n"
                                                          "property list uchar int vertex_indices \0\0\0_header\n"
                                                          "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                                                          180));
  const auto start = std::chrono::steady_clock::now();
  requireRefused("info " + quote(ply), ply, {"header line 8", "control byte"}, "");
  // More fuzz findings, each a hang or crash inside assimp: the header is checked line by line.
  const std::string noEnd = f.write("send.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                                "property float y\nproperty float z\nsend_header\n0 0 0\n");
  // An unknown header line is skipped (real writers put free text there), so this one is
  // refused for what it lacks.
  requireRefused("info " + quote(noEnd), noEnd, {"header", "must end with an end_header line"}, "");
  const std::string stray = f.write("stray.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float float y\n"
                                                 "end_header\n0\n0\n0\n");
  requireRefused("info " + quote(stray), stray, {"header line 4", "property TYPE NAME"}, "");
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(20));
}
