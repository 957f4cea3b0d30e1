// libFuzzer target: a brush tip image (render/brush_tip_image.h) from a file, decoded by
// stb_image and resampled; what loads must be the texture the loader promises: the size
// asked for, and the same texels when read again.

#include <cstdint>
#include <cstdlib>

#include "fuzz_scratch.h"
#include "render/brush_tip_image.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const overcoat::fuzz::Scratch scratch("brush_tip");
  const std::string path = scratch.write("tip.png", data, size);
  if (path.empty()) return 0;
  // The renderer's layer side, and a small one whose texels each cover many source pixels.
  for (const int side : {overcoat::kBrushTipTexturePixels, 8}) {
    overcoat::BrushTexture tip;
    try {
      tip = overcoat::loadBrushTip(path, side);
    } catch (const overcoat::Error&) {
      return 0;  // refused with a message naming the file
    }
    if (tip.sizePixels != side || tip.coverage.size() != static_cast<std::size_t>(side) * side) std::abort();
    if (overcoat::loadBrushTip(path, side).coverage != tip.coverage) std::abort();
  }
  return 0;
}
