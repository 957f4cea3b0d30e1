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
