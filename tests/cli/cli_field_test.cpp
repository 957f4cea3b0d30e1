#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_command.h"
#include "test_meshes.h"

using namespace overcoat;
using test::cli;
using test::runCommand;

TEST_CASE("overcoat info --json reports the validation keys", "[cli]") {
  const auto r = runCommand(cli() + " info " + test::dataPath("meshes/sphere_open.obj") + " --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"vertices", "triangles", "closed", "manifold", "oriented", "outward", "degenerate",
                          "components", "bbox"})
    CHECK(j.contains(key));
  CHECK(j["triangles"] == 1270);
  CHECK(j["closed"] == false);
  CHECK(j["bbox"].size() == 2);
  CHECK(j["bbox"][0].size() == 3);
  CHECK_FALSE(j["warnings"].empty());
  // An open mesh is signed by the winding number, and says why; a closed one by pseudonormals.
  CHECK(j["sign_method"] == "winding_number");
  CHECK(j["sign_reason"].get<std::string>().find("open") != std::string::npos);
  const auto closed = runCommand(cli() + " info " + test::dataPath("meshes/sphere.obj") + " --json");
  REQUIRE(closed.exitCode == 0);
  CHECK(nlohmann::json::parse(closed.out)["sign_method"] == "pseudonormal");
}

TEST_CASE("overcoat info prints a text report and fails clearly on a bad file", "[cli]") {
  const auto ok = runCommand(cli() + " info " + test::dataPath("meshes/sphere_inward.obj"));
  REQUIRE(ok.exitCode == 0);
  CHECK(ok.out.find("flipped") != std::string::npos);
  const auto missing = runCommand(cli() + " info /nonexistent/mesh.obj");
  CHECK(missing.exitCode != 0);
  CHECK(missing.err.find("/nonexistent/mesh.obj") != std::string::npos);
  CHECK(missing.err.find("no such file") != std::string::npos);
  const auto dir = runCommand(cli() + " info " + test::dataPath("meshes"));
  CHECK(dir.exitCode != 0);
  CHECK(dir.err.find("directory") != std::string::npos);
}

TEST_CASE("overcoat field --json samples value and gradient at each point", "[cli]") {
  const std::string points = (std::filesystem::temp_directory_path() / "overcoat_cli_points.txt").string();
  std::ofstream(points) << "# comment\n2 0 0\n\n0 0 0.5\n";
  const auto r = runCommand(cli() + " field " + test::dataPath("meshes/box.obj") + " --points " + points + " --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["samples"].size() == 2);
  CHECK(j["samples"][0]["value"].get<double>() == Approx(1.0));
  CHECK(j["samples"][0]["gradient"][0].get<double>() == Approx(1.0));
  CHECK(j["samples"][1]["value"].get<double>() == Approx(-0.5));
  CHECK(j["samples"][1]["p"][2].get<double>() == Approx(0.5));

  std::ofstream(points) << "1 2\n";
  const auto bad = runCommand(cli() + " field " + test::dataPath("meshes/box.obj") + " --points " + points);
  CHECK(bad.exitCode != 0);
  CHECK(bad.err.find("line 1") != std::string::npos);
  std::filesystem::remove(points);
}

TEST_CASE("overcoat --help describes every command", "[cli]") {
  const auto r = runCommand(cli() + " --help");
  CHECK(r.exitCode == 0);
  for (const char* cmd : {"info", "field"}) CHECK(r.out.find(cmd) != std::string::npos);
  const auto sub = runCommand(cli() + " field --help");
  CHECK(sub.exitCode == 0);
  CHECK(sub.out.find("--points") != std::string::npos);
}

TEST_CASE("overcoat field and compare read a painting's proxy with its sculpt strokes", "[cli]") {
  const auto dir = std::filesystem::temp_directory_path() / ("overcoat_cli_painting_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string painting = (dir / "sphere_tools.json").string();
  REQUIRE(runCommand(cli() + " paint " + test::dataPath("scripts/sphere_tools.json") + " -o " + painting).exitCode == 0);
  const auto doc = nlohmann::json::parse(test::slurp(painting));
  REQUIRE(!doc["sculpts"].empty());
  // Sample at the sculpt's own centerline: the painting's field there is lower than the
  // bare mesh's by about the sculpt amplitude.
  const auto& c = doc["sculpts"][0]["points"][0];
  const std::string points = (dir / "points.txt").string();
  std::ofstream(points) << c[0].get<double>() << " " << c[1].get<double>() << " " << c[2].get<double>() << "\n9 0 0\n";
  const auto sculpted = runCommand(cli() + " field " + painting + " --proxy ball --points " + points + " --json");
  REQUIRE(sculpted.exitCode == 0);
  const auto bare = runCommand(cli() + " field " + test::dataPath("meshes/sphere.obj") + " --points " + points + " --json");
  REQUIRE(bare.exitCode == 0);
  const auto s = nlohmann::json::parse(sculpted.out)["samples"], b = nlohmann::json::parse(bare.out)["samples"];
  const double amplitude = doc["sculpts"][0]["amplitude"].get<double>();
  CHECK(s[0]["value"].get<double>() == Approx(b[0]["value"].get<double>() - amplitude).margin(1e-6));
  CHECK(s[1]["value"].get<double>() == Approx(b[1]["value"].get<double>()).margin(1e-12));  // far away: untouched

  const auto wrong = runCommand(cli() + " field " + painting + " --proxy nosuch --points " + points);
  CHECK(wrong.exitCode != 0);
  CHECK(wrong.err.find("no proxy named 'nosuch'") != std::string::npos);
  const auto compare = runCommand(cli() + " compare " + painting + " --proxy ball --samples 2000 --json");
  CHECK(compare.exitCode == 0);
  std::filesystem::remove_all(dir);
}
