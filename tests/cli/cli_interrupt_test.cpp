// Ctrl+C during long commands (paint, turntable, export-field): SIGINT (sent by coreutils' timeout, as a terminal would) stops
// the work at its next step, the command exits 130, and what was there before stays whole.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "overcoat_cli.h"
#include "paint/painting.h"

using namespace overcoat::test;
namespace fs = std::filesystem;

namespace {

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Files in `folder` that a durable write leaves while it works (NAME.tmp.PID...).
std::size_t temporaries(const std::string& folder) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(folder)) n += e.path().filename().string().find(".tmp.") != std::string::npos;
  return n;
}

// `overcoat ARGS`, sent SIGINT after `seconds` (the command must take longer).
CommandResult interrupted(const std::string& args, double seconds) {
  const CommandResult r = runCommand("timeout --preserve-status -s INT " + std::to_string(seconds) + " " + cli() + " " + args);
  UNSCOPED_INFO("$ overcoat " << args << " (SIGINT after " << seconds << " s) -> " << r.exitCode << "\n" << r.out << r.err);
  return r;
}

}  // namespace

TEST_CASE("Ctrl+C during paint exits 130 and leaves the painting and report as they were", "[cli][interrupt]") {
  const TempFolder folder("interrupt-paint");
  const std::string painting = folder.file("head.json"), report = folder.file("head.report.json");
  std::ofstream(painting) << "the painting from before\n";
  std::ofstream(report) << "the report from before\n";
  // The 7,864-action head demo replays for seconds; the interrupt comes well before its end.
  const CommandResult r =
      interrupted("paint " + dataPath("demos/head/input.json") + " -o " + painting + " --report " + report, 0.5);
  CHECK(r.exitCode == 130);
  CHECK(r.err.find("painting interrupted") != std::string::npos);
  CHECK(contents(painting) == "the painting from before\n");
  CHECK(contents(report) == "the report from before\n");
  CHECK(temporaries(fs::path(painting).parent_path().string()) == 0);
}

TEST_CASE("Ctrl+C during turntable exits 130: frames written are whole, the rest as they were, no video",
          "[cli][interrupt]") {
  const TempFolder folder("interrupt-turntable");
  const std::string painting = paintSphereTools(folder);
  const std::string frames = folder.file("frames");
  fs::create_directories(frames);
  const std::string last = (fs::path(frames) / "frame_0359.png").string();
  std::ofstream(last) << "a frame from before\n";
  // 360 frames take far longer than the interrupt's second.
  const CommandResult r = interrupted("turntable " + painting + " -o " + frames + " --frames 360 --size 320x200", 1.0);
  CHECK(r.exitCode == 130);
  CHECK(r.err.find("rendering frames interrupted") != std::string::npos);
  CHECK(contents(last) == "a frame from before\n");
  std::size_t written = 0;
  for (const auto& e : fs::directory_iterator(frames))
    if (e.path() != fs::path(last)) {
      ++written;
      CHECK(contents(e.path().string()).rfind("\x89PNG\r\n\x1a\n", 0) == 0);  // each one a whole PNG
    }
  INFO(written << " frames written before the interrupt");
  CHECK(written < 359);
  CHECK(temporaries(frames) == 0);
}

TEST_CASE("Ctrl+C during export-field's band fill exits 130 and leaves the .vdb from before", "[cli][interrupt]") {
  const TempFolder folder("interrupt-export-field");
  const std::string vdb = folder.file("head.vdb");
  std::ofstream(vdb) << "the level set from before\n";
  // The head proxy at 4 mm voxels: about 20,000 leaves, seconds of filling.
  const CommandResult r =
      interrupted("export-field " + dataPath("demos/head/head.obj") + " -o " + vdb + " --voxel 0.004", 0.5);
  CHECK(r.exitCode == 130);
  CHECK(r.err.find("filling the band interrupted") != std::string::npos);
  CHECK(contents(vdb) == "the level set from before\n");
  CHECK(temporaries(fs::path(vdb).parent_path().string()) == 0);
}

TEST_CASE("Ctrl+C during a glTF export exits 130 and leaves the .glb from before", "[cli][interrupt]") {
  const TempFolder folder("interrupt-export");
  // The sphere-tools painting with its strokes repeated: seconds to read and export.
  const overcoat::Painting base = overcoat::loadPainting(paintSphereTools(folder));
  overcoat::Painting big = base;
  big.strokes.clear();
  for (std::size_t k = 0, seq = 1; k < 4000; ++k)
    for (overcoat::PaintingStroke s : base.strokes) {
      s.seq = seq++;
      big.strokes.push_back(std::move(s));
    }
  const std::string painting = folder.file("big.cbor"), glb = folder.file("strokes.glb");
  overcoat::savePainting(big, painting);
  std::ofstream(glb) << "the export from before\n";
  const CommandResult r = interrupted("export " + painting + " --format gltf --with-proxies -o " + glb, 0.5);
  CHECK(r.exitCode == 130);
  CHECK((r.err.find("exporting interrupted") != std::string::npos || r.err.find("reading interrupted") != std::string::npos));
  CHECK(contents(glb) == "the export from before\n");
  CHECK(temporaries(folder.file("")) == 0);
  // Not interrupted, the same export writes the whole .glb.
  REQUIRE(overcoatCli("export " + painting + " --format gltf -o " + glb).exitCode == 0);
  CHECK(contents(glb).rfind("glTF", 0) == 0);
}
