// `overcoat compare`, `overcoat export-field` and `overcoat field --cached`, run as a user would.

#include <array>
#include <cmath>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "cache/vdb_file.h"
#include "test_meshes.h"

namespace fs = std::filesystem;

namespace {

struct RunResult {
  int exitCode = -1;
  std::string out;  // stdout and stderr together
};

RunResult runCli(const std::string& args) {
  RunResult r;
  const std::string command = std::string(OVERCOAT_CLI) + " " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string mesh(const std::string& name) { return overcoat::test::dataPath("meshes/" + name); }

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / ("overcoat_cache_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("overcoat compare --json reports error, speed and memory against the eager band", "[cache][cli]") {
  const RunResult r = runCli("compare " + mesh("sphere.obj") + " --samples 2000 --seed 3 --json");
  REQUIRE(r.exitCode == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"voxel_size", "samples", "error_voxels", "sign_flips", "exact_us", "cached_us", "speedup",
                          "lazy_bytes", "lazy_fill_s", "eager_bytes", "eager_build_s"})
    CHECK(j.contains(key));
  CHECK(j["samples"] == 2000);
  CHECK(j["voxel_size"].get<double>() > 0.0);
  CHECK(j["error_voxels"]["p99"].get<double>() <= j["tolerance_voxels"].get<double>());
  CHECK(j["error_voxels"]["p50"].get<double>() <= j["error_voxels"]["p99"].get<double>());
  CHECK(j["error_voxels"]["max"].get<double>() <= 0.87);
  CHECK(j["sign_flips_beyond_tolerance"] == 0);
  CHECK(j["lazy_bytes"].get<double>() > 0);
  CHECK(j["eager_bytes"].get<double>() > 0);
  CHECK(j["speedup"].get<double>() == Approx(j["exact_us"].get<double>() / j["cached_us"].get<double>()));

  // The same seed gives the same points, hence the same errors.
  const nlohmann::json again = nlohmann::json::parse(runCli("compare " + mesh("sphere.obj") + " --samples 2000 --seed 3 --json").out);
  CHECK(again["error_voxels"] == j["error_voxels"]);

  const RunResult text = runCli("compare " + mesh("torus.obj") + " --samples 500 --level 0.02 --band 2 --voxel 0.02");
  REQUIRE(text.exitCode == 0);
  CHECK(text.out.find("sign flips") != std::string::npos);
  CHECK(text.out.find("eager band") != std::string::npos);
}

TEST_CASE("overcoat compare and export-field reject bad flags and sources with a message", "[cache][cli]") {
  const std::string s = mesh("sphere.obj");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"compare " + s + " --voxel -1", "--voxel"},
      {"compare " + s + " --voxel 0", "--voxel"},
      {"compare " + s + " --voxel nan", "--voxel"},
      {"compare " + s + " --voxel 1e-7", "voxels across"},
      {"compare " + s + " --band 0", "--band"},
      {"compare " + s + " --band -3", "--band"},
      {"compare " + s + " --samples 0", "--samples"},
      {"compare " + s + " --samples -5", "--samples"},
      {"compare " + s + " --level inf", "--level"},
      {"compare " + s + " --level 100", "points"},  // a band too thin in its sampling box
      {"compare " + s + " --level -2", "points"},   // no band at all: inside the unit sphere
      {"compare " + s + " --proxy nosuch", "nosuch"},
      {"compare " + s + " --voxel abc", "voxel"},
      {"compare /nonexistent/mesh.obj", "/nonexistent/mesh.obj"},
      {"compare /nonexistent/painting.json", "/nonexistent/painting.json"},
      {"export-field " + s + " -o out.txt", ".vdb"},
      {"export-field " + s + " -o /nonexistent-dir/out.vdb", "/nonexistent-dir/out.vdb"},
      {"export-field " + s + " -o x.vdb --band 0", "--band"},
      {"export-field " + s + " -o x.vdb --voxel -0.1", "--voxel"},
      {"export-field /nonexistent/painting.json -o x.vdb", "/nonexistent/painting.json"},
      {"export-field " + s, "-o"},
  };
  for (const auto& [args, needle] : bad) {
    const RunResult r = runCli(args);
    INFO(args << "\n" << r.out);
    CHECK(r.exitCode != 0);
    CHECK(r.out.find(needle) != std::string::npos);
  }
  CHECK(!fs::exists("x.vdb"));
}

TEST_CASE("overcoat export-field writes a level set that OpenVDB reads back", "[cache][cli]") {
  const fs::path dir = tempDir();
  const fs::path out = dir / "star.vdb";
  const RunResult r = runCli("export-field " + mesh("star.obj") + " -o " + out.string() + " --band 2 --voxel 0.02");
  INFO(r.out);
  REQUIRE(r.exitCode == 0);
  CHECK(r.out.find("wrote") != std::string::npos);
  const auto grids = overcoat::readVdbGridSummaries(out.string());
  REQUIRE(grids.size() == 1);
  CHECK(grids[0].name == "surface");
  CHECK(grids[0].gridClass == "level set");
  CHECK(grids[0].voxelSize == Approx(0.02));
  CHECK(grids[0].background == Approx(0.04));
  CHECK(grids[0].activeVoxels > 1000);
  for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path() == out);  // no temp file left
  fs::remove_all(dir);
}

TEST_CASE("overcoat field --cached agrees with the exact field", "[cache][cli]") {
  const fs::path dir = tempDir();
  const fs::path points = dir / "points.txt";
  {
    std::ofstream f(points);
    f << "1.0 0.0 0.0\n0.0 0.99 0.01\n0.3 0.3 0.9\n5 5 5\n0 0 0\n";
  }
  const RunResult exact = runCli("field " + mesh("sphere.obj") + " --points " + points.string() + " --json");
  const RunResult cached = runCli("field " + mesh("sphere.obj") + " --points " + points.string() + " --json --cached");
  REQUIRE(exact.exitCode == 0);
  REQUIRE(cached.exitCode == 0);
  const auto e = nlohmann::json::parse(exact.out)["samples"], c = nlohmann::json::parse(cached.out)["samples"];
  REQUIRE(e.size() == 5);
  REQUIRE(c.size() == 5);
  const double h = 2.0 * std::sqrt(3.0) / 256.0 * 1.01;  // about the default voxel of the unit sphere
  for (std::size_t i = 0; i < 5; ++i) CHECK(std::abs(e[i]["value"].get<double>() - c[i]["value"].get<double>()) <= 0.05 * h);
  CHECK(e[3]["value"] == c[3]["value"]);  // far: answered exactly
  fs::remove_all(dir);
}
