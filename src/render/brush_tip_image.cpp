#include "render/brush_tip_image.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "util/error.h"

// Private to this file: the test programs that read PNGs link their own copy.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wshadow"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace overcoat {
namespace {

struct Coverage {
  int width = 0, height = 0;
  std::vector<float> texels;  // 0..1, row-major
  float at(int x, int y) const {
    return texels[static_cast<std::size_t>(std::clamp(y, 0, height - 1)) * width + std::clamp(x, 0, width - 1)];
  }
};

// The largest tip file read, bytes: a 4096-pixel square RGBA image stored uncompressed.
constexpr std::uintmax_t kMaxTipFileBytes = 4096ull * 4096ull * 4ull + (1u << 20);

std::string readTipFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw IoError(path, "", "the brush tip image cannot be opened (missing, a directory or unreadable)");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw IoError(path, "", "the brush tip image cannot be read");
  if (size > kMaxTipFileBytes)
    throw FormatError(path, "", "the brush tip file is " + std::to_string(size) + " bytes; a tip image of at most " +
                                    std::to_string(kMaxBrushTipPixels) + " pixels a side is smaller");
  std::ifstream in(path, std::ios::binary);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size))) throw IoError(path, "", "the brush tip image cannot be read");
  return bytes;
}

// The PNG as stb_image may read it. stb_image grows its buffer to what a chunk's length
// field claims before it reads the chunk (up to 2 GB for a few bytes of file), so every
// chunk must end inside the file first; and an empty IDAT chunk, which carries no data, is
// left out (stb_image would copy its zero bytes to a buffer it has not allocated yet).
std::string checkedPng(const std::string& path, const std::string& bytes) {
  static const char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 8 || bytes.compare(0, 8, kSignature, 8) != 0) return bytes;  // stb_image says what it is not
  const auto byteAt = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])); };
  std::string kept = bytes.substr(0, 8);
  std::size_t at = 8;
  while (at + 8 <= bytes.size()) {
    const std::uint32_t length = byteAt(at) << 24 | byteAt(at + 1) << 16 | byteAt(at + 2) << 8 | byteAt(at + 3);
    std::string type;  // as text: a fuzzed file's type bytes need not be printable
    for (std::size_t k = at + 4; k < at + 8; ++k) {
      const unsigned char c = static_cast<unsigned char>(bytes[k]);
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      type += c >= 0x20 && c < 0x7f ? std::string(1, static_cast<char>(c)) : std::string(hex);
    }
    if (12ull + length > bytes.size() - at)
      throw FormatError(path, "byte " + std::to_string(at),
                        "the PNG chunk '" + type + "' claims " + std::to_string(length) + " bytes, beyond the file's end");
    if (type == "IEND") return kept + bytes.substr(at);
    if (!(type == "IDAT" && length == 0)) kept += bytes.substr(at, 12 + length);
    at += 12 + length;
  }
  return kept + bytes.substr(at);  // no IEND: stb_image says what is missing
}

Coverage readCoverage(const std::string& path) {
  const std::string file = checkedPng(path, readTipFile(path));
  const auto* data = reinterpret_cast<const stbi_uc*>(file.data());
  const int size = static_cast<int>(file.size());
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(data, size, &w, &h, &channels))
    throw FormatError(path, "", std::string("not a PNG image stb_image can read (") + stbi_failure_reason() + ")");
  if (w > kMaxBrushTipPixels || h > kMaxBrushTipPixels)
    throw FormatError(path, "", "the brush tip is " + std::to_string(w) + "x" + std::to_string(h) +
                                    " pixels; at most " + std::to_string(kMaxBrushTipPixels) + " a side is read");
  // Read as grey + alpha (RGB becomes its luminance). An alpha that is not opaque
  // everywhere is the coverage; otherwise the grey is (a grey image saved with alpha).
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(stbi_load_from_memory(data, size, &w, &h, &channels, 2), stbi_image_free);
  if (!pixels) throw FormatError(path, "", std::string("the brush tip image cannot be decoded (") + stbi_failure_reason() + ")");
  const std::size_t count = static_cast<std::size_t>(w) * h;
  bool alphaCovers = false;
  for (std::size_t i = 0; i < count && !alphaCovers; ++i) alphaCovers = pixels.get()[2 * i + 1] != 255;
  Coverage c;
  c.width = w;
  c.height = h;
  c.texels.resize(count);
  for (std::size_t i = 0; i < count; ++i) c.texels[i] = pixels.get()[2 * i + (alphaCovers ? 1 : 0)] / 255.0f;
  return c;
}

// The mean of the source over the footprint [x0, x1) x [y0, y1) (source pixels), each
// source pixel weighted by its overlap. A footprint one pixel wide is linear interpolation.
double boxAverage(const Coverage& c, double x0, double x1, double y0, double y1) {
  double sum = 0.0, weight = 0.0;
  for (int y = static_cast<int>(std::floor(y0)); y < static_cast<int>(std::ceil(y1)); ++y) {
    const double wy = std::min(y1, y + 1.0) - std::max(y0, double(y));
    for (int x = static_cast<int>(std::floor(x0)); x < static_cast<int>(std::ceil(x1)); ++x) {
      const double wx = std::min(x1, x + 1.0) - std::max(x0, double(x));
      sum += wx * wy * c.at(x, y);
      weight += wx * wy;
    }
  }
  return weight > 0.0 ? sum / weight : 0.0;
}

}  // namespace

BrushTexture loadBrushTip(const std::string& path, int size) {
  if (size < 8) throw ArgumentError("loadBrushTip", "brush textures need at least 8 texels a side");
  const Coverage source = readCoverage(path);
  BrushTexture t;
  t.sizePixels = size;
  t.coverage.resize(static_cast<std::size_t>(size) * size);
  const double sx = double(source.width) / size, sy = double(source.height) / size;  // source pixels a texel
  // Per axis: the texel's own footprint where the image shrinks, one pixel where it grows.
  const double wx = std::max(sx, 1.0), wy = std::max(sy, 1.0);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const double cx = (i + 0.5) * sx, cy = (j + 0.5) * sy;
      const double c = boxAverage(source, cx - 0.5 * wx, cx + 0.5 * wx, cy - 0.5 * wy, cy + 0.5 * wy);
      t.coverage[static_cast<std::size_t>(j) * size + i] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(c, 0.0, 1.0)));
    }
  return t;
}

}  // namespace overcoat
