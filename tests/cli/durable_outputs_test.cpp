// Every output kind goes through the one durable writer (util/durable_file.h): a writer of
// each, killed with SIGKILL part-way, leaves the previous complete file or the new one,
// never a torn one. Paintings (JSON text and CBOR), PNG stills, .vdb level sets and glTF
// binaries by their own writers in a forked child, over and over, killed 0 to 9 ms after
// the temporary file appears (so every kill lands in the write, whatever the machine's
// load); the turntable's video through the command, with a stand-in ffmpeg that writes
// slowly.

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>

#include "cache/field_cache.h"
#include "cache/level_set_export.h"
#include "cache/vdb_file.h"
#include "field/proxy_field.h"
#include "kill_during_writes.h"
#include "overcoat_cli.h"
#include "paint/painting.h"
#include "render/gltf_export.h"
#include "render/png_writer.h"
#include "render/render_scene.h"
#include "util/durable_file.h"

using namespace overcoat;
namespace fs = std::filesystem;

namespace {

// The sphere-tools painting (test::paintSphereTools) with its strokes repeated `copies`
// times, in `color`: megabytes to write, so kills land mid-write.
Painting bigPainting(const Painting& base, int copies, double color) {
  Painting p = base;
  p.strokes.clear();
  std::size_t seq = 1;
  for (int k = 0; k < copies; ++k)
    for (PaintingStroke s : base.strokes) {
      s.seq = seq++;
      s.brush.color[0] = color;
      p.strokes.push_back(std::move(s));
    }
  return p;
}

// Runs `work` in a forked child (its own threads: the test process keeps none of TBB's);
// its exit status.
int inChild(const std::function<int()>& work) {
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    int code = 1;
    try {
      code = work();
    } catch (...) {
      code = 2;
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The sphere's band at `across` voxels over its diagonal, filled, ready to export.
std::unique_ptr<FieldCache> sphereBand(const ProxyField& field, double across) {
  FieldCacheOptions options;
  options.voxelSize = field.meshDistance().bounds().diagonal() / across;
  options.memoryCapBytes = std::numeric_limits<std::size_t>::max();
  options.exactAtFeatures = false;
  auto cache = std::make_unique<FieldCache>(field, options);
  cache->fillBands(field.meshDistance().mesh().vertices);
  return cache;
}

// `path` starts as oldCopy's bytes; `write` saves newCopy's content there, over and over in
// a child, killed 0 to 9 ms after its temporary file appears (every kill lands in a write,
// whatever the machine's load). The target must always hold the old or the new bytes.
void checkKilledWrites(const std::string& path, const std::string& oldCopy, const std::string& newCopy,
                       const std::function<void()>& write) {
  const std::string oldBytes = test::slurp(oldCopy), newBytes = test::slurp(newCopy);
  REQUIRE(oldBytes != newBytes);
  fs::copy_file(oldCopy, path, fs::copy_options::overwrite_existing);
  const int killedMidWrite = test::killDuringWrites(
      path, write, [&] { fs::copy_file(oldCopy, path, fs::copy_options::overwrite_existing); },
      [&](const std::string& bytes) { return bytes == oldBytes || bytes == newBytes; }, 10, 0, 1, {},
      /*afterTempAppears=*/true);  // a PNG or glTF is made whole before its file is opened
  INFO("kills that landed mid-write: " << killedMidWrite);
  CHECK(killedMidWrite > 0);
}

}  // namespace

TEST_CASE("a painting killed mid-save, as JSON text or CBOR, is the previous file or the new one", "[cli][atomic]") {
  const test::TempFolder folder("durable-painting");
  const Painting base = loadPainting(test::paintSphereTools(folder));
  const Painting before = bigPainting(base, 400, 0.25), after = bigPainting(base, 400, 0.75);
  for (const char* name : {"big.json", "big.cbor"}) {
    INFO(name);
    const std::string path = folder.file(name), oldCopy = folder.file(std::string("old_") + name),
                      newCopy = folder.file(std::string("new_") + name);
    savePainting(before, oldCopy);
    savePainting(after, newCopy);
    REQUIRE(fs::file_size(oldCopy) > (2u << 20));
    checkKilledWrites(path, oldCopy, newCopy, [&] { savePainting(after, path); });
  }
}

TEST_CASE("a PNG still killed mid-write is the previous file or the new one", "[cli][atomic]") {
  const test::TempFolder folder("durable-png");
  // Noise does not compress: a few megabytes of PNG.
  const auto noise = [](std::uint32_t seed) {
    RgbaImage image(1200, 1200);
    std::mt19937 rng(seed);
    for (std::uint8_t& v : image.pixels) v = static_cast<std::uint8_t>(rng());
    return image;
  };
  const RgbaImage before = noise(1), after = noise(2);
  const std::string path = folder.file("still.png"), oldCopy = folder.file("old.png"), newCopy = folder.file("new.png");
  writePngAtomic(oldCopy, before);
  writePngAtomic(newCopy, after);
  checkKilledWrites(path, oldCopy, newCopy, [&] { writePngAtomic(path, after); });
}

TEST_CASE("a .vdb level set killed mid-write is the previous file or the new one", "[cli][atomic]") {
  const test::TempFolder folder("durable-vdb");
  const std::string path = folder.file("surface.vdb"), oldCopy = folder.file("old.vdb");
  // A .vdb carries a fresh UUID each time it is written: files are told apart by what they
  // hold, read in a child (OpenVDB counts voxels with TBB's threads).
  const auto activeVoxels = [](const std::string& file) {
    return static_cast<std::uint64_t>(inChild([&] {
      const std::vector<VdbGridSummary> grids = readVdbGridSummaries(file);
      if (grids.size() != 1 || grids[0].name != "surface") return 0;
      // Exit statuses hold a byte: the count's class, coarse (1) or fine (2).
      return grids[0].activeVoxels < 40000 ? 1 : 2;
    }));
  };
  REQUIRE(inChild([&] {
            const ProxyField field(test::loadTestMesh("sphere.obj"));
            writeLevelSetVdb(*sphereBand(field, 48), oldCopy);
            return 0;
          }) == 0);
  REQUIRE(activeVoxels(oldCopy) == 1);
  fs::copy_file(oldCopy, path);
  std::unique_ptr<ProxyField> field;
  std::unique_ptr<FieldCache> fine;
  const int killedMidWrite = test::killDuringWrites(
      path, [&] { writeLevelSetVdb(*fine, path); },
      [&] { fs::copy_file(oldCopy, path, fs::copy_options::overwrite_existing); },
      [&](const std::string&) {
        const std::uint64_t kind = activeVoxels(path);
        return kind == 1 || kind == 2;  // the coarse file before, or the fine one
      },
      8, 0, 1,
      [&] {
        field = std::make_unique<ProxyField>(test::loadTestMesh("sphere.obj"));
        fine = sphereBand(*field, 256);
      },
      /*afterTempAppears=*/true);  // the grid is built before the file is opened
  INFO("kills that landed mid-write: " << killedMidWrite);
  CHECK(killedMidWrite > 0);
}

TEST_CASE("a glTF binary killed mid-write is the previous file or the new one", "[cli][atomic]") {
  const test::TempFolder folder("durable-gltf");
  const Painting base = loadPainting(test::paintSphereTools(folder));
  const std::string path = folder.file("strokes.glb"), oldCopy = folder.file("old.glb"), newCopy = folder.file("new.glb");
  // The export's bytes, made in children (the proxies' fields use TBB's threads).
  for (const auto& [painting, file] : {std::pair{bigPainting(base, 300, 0.25), oldCopy}, std::pair{bigPainting(base, 300, 0.75), newCopy}})
    REQUIRE(inChild([&, &painting = painting, &file = file] {
              RenderScene scene = renderSceneFromPainting(painting, file, true);
              attachPaintingProxies(scene, painting);
              GltfExportOptions options;
              options.withProxies = true;
              writeFileDurably(file, paintingToGlb(painting, scene, file, options).glb);
              return 0;
            }) == 0);
  REQUIRE(fs::file_size(oldCopy) > (1u << 20));
  const std::string newBytes = test::slurp(newCopy);
  checkKilledWrites(path, oldCopy, newCopy, [&] { writeFileDurably(path, newBytes); });
}

TEST_CASE("overcoat turntable killed while its video is encoded leaves the previous video", "[cli][atomic]") {
  const test::TempFolder folder("durable-video");
  const std::string painting = test::paintSphereTools(folder);
  // A stand-in ffmpeg that writes its output (the last argument) a block at a time, slowly,
  // and marks in `marker` that it has begun: the kill then lands mid-encode.
  const std::string bin = folder.file("bin"), marker = folder.file("encoding");
  fs::create_directories(bin);
  {
    std::ofstream script(bin + "/ffmpeg");
    script << "#!/bin/sh\nfor last; do :; done\n: > '" << marker << "'\n"
           << "i=0\nwhile [ $i -lt 40 ]; do printf 'new video block %04d\\n' $i >> \"$last\"; sleep 0.02; i=$((i+1)); done\n";
  }
  fs::permissions(bin + "/ffmpeg", fs::perms::owner_all);
  const std::string video = folder.file("turn.mp4");
  std::ofstream(video) << "the previous video\n";
  const std::string turntable = "PATH='" + bin + ":/usr/bin:/bin' " + test::cli() + " turntable '" + painting +
                                "' -o '" + folder.file("frames") + "' --frames 2 --size 32x24 -q --video '" + video + "'";
  int midEncode = 0;
  for (int round = 0; round < 6; ++round) {
    fs::remove(marker);
    // Killed 0.1 to 0.6 s after the encoder began (it takes 0.8 s): kill -9 from the shell.
    const test::CommandResult r = test::runCommand(
        "(" + turntable + ") & pid=$!; while [ ! -e '" + marker + "' ] && kill -0 $pid 2>/dev/null; do sleep 0.01; done; " +
        "sleep " + std::to_string(0.1 + 0.1 * round) + "; kill -9 $pid; wait $pid; echo $?");
    INFO("round " << round << ": " << r.out << r.err);
    CHECK(test::slurp(video) == "the previous video\n");
    midEncode += fs::exists(marker) && r.out.find("137") != std::string::npos;
  }
  CHECK(midEncode > 0);
  // Not killed, the whole new video replaces it.
  REQUIRE(test::runCommand(turntable).exitCode == 0);
  CHECK(test::slurp(video).find("new video block 0039") != std::string::npos);
}
