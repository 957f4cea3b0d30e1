// PNG stills and frames go through the durable writer: a kill mid-write leaves the previous
// PNG or the new one, never a torn file.

#include <catch2/catch.hpp>
#include <filesystem>
#include <random>

#include "kill_during_writes.h"
#include "render/png_writer.h"
#include "util/error.h"

using namespace overcoat;

namespace {

// Noise, so stb's encoder takes long enough (tens of ms) for kills to land mid-write.
RgbaImage noiseImage(int size, unsigned seed) {
  RgbaImage image(size, size);
  std::mt19937 rng(seed);
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
    for (int c = 0; c < 3; ++c) image.pixels[i + c] = static_cast<std::uint8_t>(rng());
    image.pixels[i + 3] = 255;
  }
  return image;
}

}  // namespace

TEST_CASE("a PNG writer killed with SIGKILL mid-write leaves the previous PNG intact", "[render][atomic]") {
  const auto dir = std::filesystem::temp_directory_path() / ("overcoat_png_kill_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "still.png").string();
  const RgbaImage oldImage = noiseImage(1200, 1), newImage = noiseImage(1200, 2);
  writePngAtomic(path, newImage);
  const std::string newBytes = test::slurp(path);
  writePngAtomic(path, oldImage);
  const std::string oldBytes = test::slurp(path);
  REQUIRE(oldBytes != newBytes);
  const int killedMidWrite = test::killDuringWrites(
      path, [&] { writePngAtomic(path, newImage); }, [&] { writePngAtomic(path, oldImage); },
      [&](const std::string& bytes) { return bytes == oldBytes || bytes == newBytes; }, 10, 5, 23);
  INFO("kills that landed mid-write: " << killedMidWrite);
  CHECK(killedMidWrite > 0);
  // Into a folder that does not exist: refused, naming the file, nothing written.
  CHECK_THROWS_WITH(writePngAtomic((dir / "missing" / "x.png").string(), oldImage),
                    Catch::Contains("x.png") && Catch::Contains("does not exist"));
  std::filesystem::remove_all(dir);
}
