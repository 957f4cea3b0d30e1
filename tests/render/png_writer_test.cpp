// PNG stills and frames go through the durable writer (util/durable_file.h): the new PNG
// is written beside the target and renamed over it, so a kill leaves one PNG or the other.

#include <catch2/catch.hpp>
#include <filesystem>
#include <random>

#include "run_command.h"
#include "render/png_writer.h"
#include "util/error.h"

using namespace overcoat;

namespace {

// Noise: a PNG of some size.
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

TEST_CASE("a PNG is written beside its target and renamed over it, never into it", "[render][atomic]") {
  // stb encodes in memory and writes at the end, so kills seldom land mid-write; instead:
  // a hard link to the old PNG shares its inode, and an in-place write would change it.
  const auto dir = std::filesystem::temp_directory_path() / ("overcoat_png_durable_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "still.png").string(), link = (dir / "old.png").string();
  const RgbaImage oldImage = noiseImage(300, 1), newImage = noiseImage(300, 2);
  writePngAtomic(path, oldImage);
  const std::string oldBytes = test::slurp(path);
  std::filesystem::create_hard_link(path, link);
  writePngAtomic(path, newImage);
  CHECK(test::slurp(link) == oldBytes);  // the old inode untouched
  CHECK(test::slurp(path) != oldBytes);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  CHECK(files == 2);  // no temporary file left behind
  // Into a folder that does not exist: refused, naming the file, nothing written.
  CHECK_THROWS_WITH(writePngAtomic((dir / "missing" / "x.png").string(), oldImage),
                    Catch::Contains("x.png") && Catch::Contains("does not exist"));
  std::filesystem::remove_all(dir);
}
