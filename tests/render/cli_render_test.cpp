// `overcoat render` and `overcoat turntable` driven as a user would.

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "render_fixtures.h"
#include "run_command.h"

#define STB_IMAGE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

using namespace overcoat;
namespace fs = std::filesystem;
using test::cli;
using test::runCommand;

namespace {

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  std::array<int, 4> at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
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

// A painting with one green stroke across the middle of a 96x64 "front" camera, and a
// second camera "small".
std::string writePainting(const fs::path& dir) {
  const Camera front = test::testCamera(Vec3(0, 0, 5), 96, 64);
  const Camera small = front.withSize(48, 32);
  const RenderStroke s = test::paintStroke(front, test::imageLine({20, 32}, {76, 32}, 6), 8.0, Vec4(0, 1, 0, 1), 1,
                                           test::sphereHit(Vec3::Zero(), 1.2));
  return test::writePainting(dir / "painting.json", {{"front", front}, {"small", small}}, {s});
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

}  // namespace

TEST_CASE("overcoat render writes the painting camera's view as a PNG", "[render][cli]") {
  const fs::path dir = test::scratchFolder("cli_render");
  const std::string painting = writePainting(dir);
  const auto r = runCommand(cli() + " render " + q(painting) + " -o " + q(dir / "out.png"));
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const Png png = readPng(dir / "out.png");
  CHECK(png.width == 96);
  CHECK(png.height == 64);
  CHECK(png.at(48, 32) == std::array<int, 4>{0, 255, 0, 255});
  CHECK(png.at(48, 5) == std::array<int, 4>{255, 255, 255, 255});

  // --camera by name at its own size; --size overrides; transparent background keeps alpha.
  REQUIRE(runCommand(cli() + " render " + q(painting) + " -o " + q(dir / "small.png") + " --camera small -q").exitCode == 0);
  CHECK(readPng(dir / "small.png").width == 48);
  REQUIRE(runCommand(cli() + " render " + q(painting) + " -o " + q(dir / "big.png") +
                     " --size 192x128 --background 0,0,0,0 --depth-offset 0.001 -q")
              .exitCode == 0);
  const Png big = readPng(dir / "big.png");
  CHECK(big.height == 128);
  CHECK(big.at(2, 2)[3] == 0);
  CHECK(big.at(96, 64) == std::array<int, 4>{0, 255, 0, 255});
  // An orbit from behind still sees the stroke (through the canvas: nothing occludes splats).
  REQUIRE(runCommand(cli() + " render " + q(painting) + " -o " + q(dir / "orbit.png") +
                     " --orbit 180,0 --show-centerlines --show-proxies -q")
              .exitCode == 0);
  CHECK(fs::exists(dir / "orbit.png"));
  // No temporary files left beside the outputs.
  for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("overcoat render rejects bad flags and bad paintings clearly, writing nothing", "[render][cli]") {
  const fs::path dir = test::scratchFolder("cli_render_bad");
  const std::string painting = writePainting(dir);
  const fs::path out = dir / "out.png";
  struct Case {
    std::string args;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"--size 0x0", "--size"},
      {"--size 20000x100", "too large"},
      {"--size 12by4", "WIDTHxHEIGHT"},
      {"--camera nope", "no camera named 'nope'"},
      {"--orbit 10", "AZ_DEG,EL_DEG"},
      {"--orbit 0,120", "[-90, 90]"},
      {"--background 1,0", "R,G,B"},
      {"--depth-offset -1", "--depth-offset"},
      {"--depth-offset abc", "--depth-offset"},
      {"--splat-order depth", "--splat-order"},
      {"--fit 0", "--fit"},
      {"--fit 1.5", "(0, 1]"},
      {"--camera small --orbit 0,0", "excludes"},
  };
  for (const Case& c : cases) {
    const auto r = runCommand(cli() + " render " + q(painting) + " -o " + q(out) + " " + c.args);
    INFO(c.args << " -> " << r.err);
    CHECK(r.exitCode != 0);
    CHECK(r.err.find(c.expected) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
  // A bad painting: the file, the JSON path and the problem.
  nlohmann::json doc = nlohmann::json::parse(test::slurp(painting));
  doc["strokes"][0]["points"][2] = {1.0, "oops", 0.0};
  const std::string bad = test::writeJson(dir / "bad.json", doc);
  const auto r = runCommand(cli() + " render " + q(bad) + " -o " + q(out));
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("bad.json") != std::string::npos);
  CHECK(r.err.find("strokes[0].points[2][1]") != std::string::npos);
  CHECK(r.err.find("expected a number") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  // A brush tip image that is not there: the painting, the stroke and the tip file.
  nlohmann::json tipless = nlohmann::json::parse(test::slurp(painting));
  tipless["strokes"][0]["brush"]["tip"] = "tips/gone.png";
  const std::string noTip = test::writeJson(dir / "no_tip.json", tipless);
  const auto t = runCommand(cli() + " render " + q(noTip) + " -o " + q(out));
  INFO(t.err);
  CHECK(t.exitCode != 0);
  CHECK(t.err.find("no_tip.json") != std::string::npos);
  CHECK(t.err.find("strokes[0].brush.tip") != std::string::npos);
  CHECK(t.err.find("gone.png") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  const auto missingDir = runCommand(cli() + " render " + q(painting) + " -o /nonexistent/dir/out.png");
  CHECK(missingDir.exitCode != 0);
  CHECK(missingDir.err.find("does not exist") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("overcoat turntable writes frame_NNNN.png for the whole turn or a --range slice", "[render][cli]") {
  const fs::path dir = test::scratchFolder("cli_turntable");
  const std::string painting = writePainting(dir);
  const fs::path frames = dir / "frames";
  auto r = runCommand(cli() + " turntable " + q(painting) + " -o " + q(frames) + " --frames 5 --size 40x30 --elevation 20");
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(frames)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png",
                                          "frame_0004.png"});
  CHECK(readPng(frames / "frame_0003.png").width == 40);
  // Not a terminal: no progress bar on stderr.
  CHECK(r.err.empty());

  // A slice on "another machine": the same names, the same pictures.
  const fs::path slice = dir / "slice";
  r = runCommand(cli() + " turntable " + q(painting) + " -o " + q(slice) + " --frames 5 --range 2:4 --size 40x30 --elevation 20 -q");
  REQUIRE(r.exitCode == 0);
  names.clear();
  for (const auto& e : fs::directory_iterator(slice)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"frame_0002.png", "frame_0003.png"});
  CHECK(test::slurp((slice / "frame_0003.png").string()) == test::slurp((frames / "frame_0003.png").string()));
  CHECK(r.out.empty());

  for (const std::string& args : {std::string("--frames 0"), std::string("--frames 5 --range 4:9"),
                                  std::string("--frames 5 --range 3:3"), std::string("--range x"),
                                  std::string("--elevation 100"), std::string("--size 0x5")}) {
    const fs::path none = dir / "none";
    r = runCommand(cli() + " turntable " + q(painting) + " -o " + q(none) + " " + args);
    INFO(args << " -> " << r.err);
    CHECK(r.exitCode != 0);
    CHECK_FALSE(r.err.empty());
    CHECK_FALSE(fs::exists(none));
  }
  fs::remove_all(dir);
}

TEST_CASE("turntable --video needs ffmpeg, says so clearly, and encodes every frame when present", "[render][cli]") {
  const fs::path dir = test::scratchFolder("cli_video");
  const std::string painting = writePainting(dir);
  // Without ffmpeg on PATH: a clear error before any frame is rendered.
  const fs::path emptyBin = dir / "emptybin";
  fs::create_directories(emptyBin);
  auto r = runCommand("PATH=" + q(emptyBin) + " " + cli() + " turntable " + q(painting) + " -o " + q(dir / "f") +
                      " --frames 3 --size 32x24 --video " + q(dir / "turn.mp4"));
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("ffmpeg is not installed") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "f"));

  // A stand-in ffmpeg that records its arguments and writes its output file.
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  {
    std::ofstream script(bin / "ffmpeg");
    script << "#!/bin/sh\necho \"$@\" > " << q(dir / "ffmpeg_args.txt") << "\nfor last; do :; done\necho video > \"$last\"\n";
  }
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  r = runCommand("PATH=" + q(bin) + ":/usr/bin:/bin " + cli() + " turntable " + q(painting) + " -o " + q(dir / "f") +
                 " --frames 3 --size 32x24 --fps 12 -q --video " + q(dir / "turn.mp4"));
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(test::slurp((dir / "turn.mp4").string()) == "video\n");
  const std::string args = test::slurp((dir / "ffmpeg_args.txt").string());
  CHECK(args.find("frame_%04d.png") != std::string::npos);
  CHECK(args.find("-framerate 12") != std::string::npos);
  CHECK(args.find("-frames:v 3") != std::string::npos);

  // A partial range cannot make the video: it says which frame is missing.
  fs::remove_all(dir / "g");
  r = runCommand("PATH=" + q(bin) + ":/usr/bin:/bin " + cli() + " turntable " + q(painting) + " -o " + q(dir / "g") +
                 " --frames 3 --range 0:2 --size 32x24 -q --video " + q(dir / "turn2.mp4"));
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("frame_0002.png is missing") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "turn2.mp4"));
  fs::remove_all(dir);
}

TEST_CASE("overcoat --help lists render and turntable", "[render][cli]") {
  const auto r = runCommand(cli() + " --help");
  CHECK(r.out.find("render") != std::string::npos);
  CHECK(r.out.find("turntable") != std::string::npos);
  const auto t = runCommand(cli() + " turntable --help");
  for (const char* flag : {"--frames", "--range", "--size", "--elevation", "--video", "--quiet"})
    CHECK(t.out.find(flag) != std::string::npos);
}
