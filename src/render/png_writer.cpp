#include "render/png_writer.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "util/durable_file.h"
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
  if (image.width < 1 || image.height < 1 || image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw IoError(path, "", "cannot write an empty or malformed image");
  DurableFile file(path);
  const RgbaImage straight = unpremultiplied(image);
  if (!stbi_write_png(file.tempPath().c_str(), image.width, image.height, 4, straight.pixels.data(), image.width * 4))
    throw IoError(path, "", "cannot write the PNG (" + std::string(std::strerror(errno)) + ")");
  file.commit();
}

}  // namespace overcoat
