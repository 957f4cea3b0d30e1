#pragma once
// PNG output through stb_image_write, written atomically: a temporary file beside the
// target, then a rename, so a reader never sees half a picture.

#include <string>

#include "render/rgba_image.h"

namespace overcoat {

// Writes `image` (premultiplied) as an 8-bit RGBA PNG with straight alpha, as PNG wants.
// Throws IoError naming the path when the folder is missing or the write fails; on
// failure nothing is left at `path` or beside it.
void writePngAtomic(const std::string& path, const RgbaImage& image);

// The image with its colour divided by alpha (straight alpha), as PNG stores it.
RgbaImage unpremultiplied(const RgbaImage& image);

}  // namespace overcoat
