#include "render/png_writer.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "util/error.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace overcoat {

RgbaImage unpremultiplied(const RgbaImage& image) {
  RgbaImage out = image;
  for (std::size_t i = 0; i + 3 < out.pixels.size(); i += 4) {
    const int a = out.pixels[i + 3];
    if (a == 0 || a == 255) {
      if (a == 0) out.pixels[i] = out.pixels[i + 1] = out.pixels[i + 2] = 0;
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      const int v = (out.pixels[i + c] * 255 + a / 2) / a;
      out.pixels[i + c] = static_cast<std::uint8_t>(std::min(v, 255));
    }
  }
  return out;
}

void writePngAtomic(const std::string& path, const RgbaImage& image) {
  namespace fs = std::filesystem;
  if (image.width < 1 || image.height < 1 || image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw IoError(path, "", "cannot write an empty or malformed image");
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw IoError(path, "", "the folder " + folder.string() + " does not exist");
  if (fs::is_directory(target, ec)) throw IoError(path, "", "is a directory");
  // Same folder as the target so the rename cannot cross file systems.
  const fs::path temp = folder / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
  const RgbaImage straight = unpremultiplied(image);
  const int ok = stbi_write_png(temp.c_str(), image.width, image.height, 4, straight.pixels.data(), image.width * 4);
  if (!ok) {
    const std::string why = std::strerror(errno);
    fs::remove(temp, ec);
    throw IoError(path, "", "cannot write the PNG (" + why + ")");
  }
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw IoError(path, "", "cannot move the finished PNG into place (" + ec.message() + ")");
  }
}

}  // namespace overcoat
