#pragma once
// Brush tips an artist brings as images (paint/brush.h, Brush::tip): a PNG whose alpha, or
// grey level (RGB: luminance) when its alpha is opaque everywhere, is the tip's coverage,
// u along the stroke left to right, v across it top to bottom. Resampled into a square
// layer of the renderer's brush texture array, next to the procedural shapes
// (brush_textures.h).

#include <string>

#include "render/brush_textures.h"

namespace overcoat {

// The largest tip image side read, pixels: a bigger one is refused rather than resampled.
inline constexpr int kMaxBrushTipPixels = 4096;

// Reads the image at `path` and resamples its coverage to sizePixels square: per axis, the
// mean over the source pixels each texel covers, or linear interpolation where the image
// is smaller. Throws
// IoError when the file cannot be read, FormatError (naming the file) when it is not an
// image stb_image reads or is larger than kMaxBrushTipPixels a side, ArgumentError for a
// sizePixels below 8.
BrushTexture loadBrushTip(const std::string& path, int sizePixels);

}  // namespace overcoat
