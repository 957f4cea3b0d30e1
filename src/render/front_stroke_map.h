#pragma once
// Which stroke is in front at each pixel of a drawn frame: the stroke of the nearest splat
// (the last one drawn) whose mask covers the pixel's centre at least half. A measure of a
// splat order (bench render.popping: how many pixels change stroke from one turntable
// frame to the next), not a renderer: opacity does not count, and a tip image counts as
// its disc.

#include <cstdint>
#include <span>
#include <vector>

#include "render/splat.h"

namespace overcoat {

struct FrontStrokeMap {
  int widthPixels = 0, heightPixels = 0;
  std::vector<std::int32_t> strokeAt;  // row-major from the top-left; SplatInstance::strokeIndex, -1: no stroke
  std::vector<std::int32_t> splatAt;   // the same pixels: that splat's index in the splats, -1: none
};

// The map of `splats` drawn in `order` (indices, back to front) on a widthPixels x
// heightPixels image. Parallel over bands of rows; the same map as a serial pass.
FrontStrokeMap frontStrokeMap(std::span<const SplatInstance> splats, std::span<const std::uint32_t> order,
                              int widthPixels, int heightPixels);

struct FrontStrokeChange {
  std::size_t changedPixels = 0;  // a stroke in either map, and not the same one
  std::size_t paintedPixels = 0;  // a stroke in either map
};

// How two maps of the same size differ. Throws ArgumentError when the sizes differ.
FrontStrokeChange frontStrokeChange(const FrontStrokeMap& before, const FrontStrokeMap& after);

}  // namespace overcoat
