#pragma once
// An 8-bit RGBA image as the renderer produces it: premultiplied alpha, rows top to bottom
// (row 0 is the top of the picture, matching image coordinates with y down).

#include <array>
#include <cstdint>
#include <vector>

namespace overcoat {

struct RgbaImage {
  int width = 0;                      // pixels
  int height = 0;                     // pixels
  std::vector<std::uint8_t> pixels;   // width * height * 4, premultiplied RGBA, top row first

  RgbaImage() = default;
  RgbaImage(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 4, 0) {}

  // Pixel (x, y): column x from the left, row y from the top.
  std::array<std::uint8_t, 4> at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    return {pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]};
  }
};

}  // namespace overcoat
