#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "util/json_reader.h"
#include "script_files.h"

using namespace overcoat;

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

int runCli(const std::string& args, const std::string& log) {
  const std::string command = std::string(OVERCOAT_CLI) + " paint " + args + " > " + log + " 2>&1";
  const int status = std::system(command.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  UNSCOPED_INFO("$ " << command << " -> " << code << "\n" << readText(log));
  return code;
}

}  // namespace

TEST_CASE("overcoat paint writes a painting and a report with the documented keys", "[paint][cli]") {
  const test::TempFolder folder("cli");
  const std::string painting = folder.file("painting.json"), report = folder.file("report.json");
  for (const char* mode : {"--exact", "--cached"}) {
    INFO(mode);
    REQUIRE(runCli(test::dataPath("scripts/sphere_tools.json") + " -o " + painting + " " + mode + " --report " + report,
                   folder.file("log.txt")) == 0);
    const nlohmann::json p = readJsonFile(painting);
    CHECK(p["format"] == "overcoat-painting");
    CHECK(p["version"] == 3);
    for (const char* key : {"input", "proxies", "cameras", "sculpts", "strokes"}) CHECK(p.contains(key));
    CHECK(p["input"]["format"] == "overcoat-input");
    REQUIRE(p["sculpts"].size() == 1);
    for (const char* key : {"points", "radius", "amplitude"}) CHECK(p["sculpts"][0].contains(key));
    REQUIRE(p["strokes"].size() >= 6);
    for (const auto& s : p["strokes"]) {
      for (const char* key : {"action", "seq", "proxy", "tool", "points", "rays", "width", "color", "pressure"})
        CHECK(s.contains(key));
      CHECK(s["points"].size() == s["rays"].size());
      CHECK(s["points"].size() == s["width"].size());
    }
    const nlohmann::json r = readJsonFile(report);
    REQUIRE(r["strokes"].size() == p["strokes"].size() + p["sculpts"].size());
    for (const auto& s : r["strokes"])
      for (const char* key : {"iterations", "energy", "fallbacks", "splits", "max_error_voxels", "polished"})
        CHECK(s.contains(key));
    CHECK(r["strokes"][0]["energy"].contains("angle"));
    CHECK(r["summary"].contains("moved_strokes"));
    for (const auto& s : r["strokes"])
      if (s["kind"] == "sculpt" && s["piece"] == 0) {
        CHECK(s.contains("carry_ms"));
        CHECK(s["reembedded_strokes"] >= s["moved_strokes"].size());
        REQUIRE(s["moved_strokes"].is_array());
        for (const auto& m : s["moved_strokes"])
          for (const char* key : {"action", "max_move", "median_move", "resplit"}) CHECK(m.contains(key));
      }
    CHECK(r["mode"] == (std::string(mode) == "--cached" ? "cached" : "exact"));
  }
}

TEST_CASE("overcoat paint: a bad script fails, names the problem and writes nothing", "[paint][cli]") {
  const test::TempFolder folder("cli-bad");
  nlohmann::json script = test::validScript();
  script["actions"][2]["points"][3] = {450, "oops"};
  const std::string input = folder.file("bad.json"), output = folder.file("out.json"), log = folder.file("log.txt");
  test::writeJson(input, script);
  CHECK(runCli(input + " -o " + output + " --report " + folder.file("report.json"), log) != 0);
  CHECK(!std::filesystem::exists(output));
  CHECK(!std::filesystem::exists(folder.file("report.json")));
  const std::string message = readText(log);
  CHECK(message.find("bad.json") != std::string::npos);
  CHECK(message.find("actions[2].points[3][1]") != std::string::npos);
  // Both output-mode flags at once is a usage error; nothing is written either.
  CHECK(runCli(test::dataPath("scripts/sphere_tools.json") + " -o " + output + " --exact --cached", log) != 0);
  CHECK(!std::filesystem::exists(output));
  // Leftover temp files are not left behind.
  for (const auto& entry : std::filesystem::directory_iterator(folder.file("")))
    CHECK(entry.path().filename().string().find(".tmp.") == std::string::npos);
}

TEST_CASE("overcoat paint writes CBOR for a .cbor name, and convert turns it back into the same JSON", "[paint][cli]") {
  const test::TempFolder folder("cli-cbor");
  const std::string json = folder.file("painting.json"), cbor = folder.file("painting.cbor"),
                    back = folder.file("back.json"), log = folder.file("log.txt");
  const std::string script = test::dataPath("scripts/sphere_tools.json");
  REQUIRE(runCli(script + " -o " + json, log) == 0);
  REQUIRE(runCli(script + " -o " + cbor, log) == 0);
  const std::string cborBytes = readText(cbor);
  REQUIRE(!cborBytes.empty());
  CHECK((static_cast<unsigned char>(cborBytes[0]) & 0xe0) == 0xa0);  // a CBOR map
  CHECK(nlohmann::json::from_cbor(cborBytes) == nlohmann::json::parse(readText(json)));
  const auto convert = [&](const std::string& args) {
    const std::string command = std::string(OVERCOAT_CLI) + " convert " + args + " > " + log + " 2>&1";
    const int status = std::system(command.c_str());
    UNSCOPED_INFO("$ " << command << "\n" << readText(log));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  REQUIRE(convert(cbor + " -o " + back) == 0);
  CHECK(readText(back) == readText(json));
  // Bad input: a broken painting, the painting itself as the output, a missing file.
  std::ofstream(folder.file("cut.cbor"), std::ios::binary) << cborBytes.substr(0, cborBytes.size() / 3);
  CHECK(convert(folder.file("cut.cbor") + " -o " + folder.file("out.json")) == 1);
  CHECK(readText(log).find("not valid CBOR") != std::string::npos);
  CHECK(!std::filesystem::exists(folder.file("out.json")));
  CHECK(convert(json + " -o " + json) != 0);
  CHECK(readText(log).find("is the painting itself") != std::string::npos);
  CHECK(convert(folder.file("missing.json") + " -o " + folder.file("out.json")) != 0);
  CHECK(!std::filesystem::exists(folder.file("out.json")));
}
