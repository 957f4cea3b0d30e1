#include "render/front_stroke_map.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "render/brush_textures.h"
#include "render/splat_tile_binner.h"
#include "util/error.h"

namespace overcoat {

namespace {

// One splat's brush frame, worked out once for all the pixels it may cover.
struct BrushFrame {
  explicit BrushFrame(const SplatInstance& splat)
      : s(splat), c(std::cos(splat.angleRadians)), sn(std::sin(splat.angleRadians)) {}

  // Whether the splat covers the image point (x, y) (pixels, origin top-left) at least half.
  bool coversHalf(double xPixels, double yPixels) const {
    const double r = s.radiusPixels;
    if (!(r > 0.0)) return false;
    const double dx = xPixels - s.xPixels, dy = yPixels - s.yPixels;
    const double u = (c * dx + sn * dy) / r, v = (-sn * dx + c * dy) / r;  // brush units, the unit disc is its diameter
    if (s.brushLayer >= static_cast<std::uint32_t>(kBrushShapeCount)) return u * u + v * v <= 1.0;
    static const std::array<BristleWave, 3> kWaves = bristleWaves(kDefaultBrushSeed);
    return brushCoverage(static_cast<BrushShape>(s.brushLayer), u, v, 1.0 / r, kWaves) >= 0.5;
  }

  const SplatInstance& s;
  double c, sn;
};

}  // namespace

FrontStrokeMap frontStrokeMap(std::span<const SplatInstance> splats, std::span<const std::uint32_t> order,
                              int widthPixels, int heightPixels) {
  if (widthPixels <= 0 || heightPixels <= 0) throw ArgumentError("frontStrokeMap", "the image must have pixels");
  FrontStrokeMap map;
  map.widthPixels = widthPixels;
  map.heightPixels = heightPixels;
  map.strokeAt.assign(static_cast<std::size_t>(widthPixels) * static_cast<std::size_t>(heightPixels), -1);
  map.splatAt.assign(map.strokeAt.size(), -1);
  constexpr int kBandRows = 16;
  const int bands = (heightPixels + kBandRows - 1) / kBandRows;
  tbb::parallel_for(0, bands, [&](int band) {
    const int rowLo = band * kBandRows, rowHi = std::min(heightPixels, rowLo + kBandRows) - 1;
    for (const std::uint32_t index : order) {
      const SplatInstance& s = splats[index];
      const SplatReach reach = splatReach(s);
      // Pixels whose centre (p + 0.5) lies within the reach.
      const int y0 = std::max(rowLo, static_cast<int>(std::ceil(s.yPixels - reach.yPixels - 0.5f)));
      const int y1 = std::min(rowHi, static_cast<int>(std::floor(s.yPixels + reach.yPixels - 0.5f)));
      if (y0 > y1) continue;
      const int x0 = std::max(0, static_cast<int>(std::ceil(s.xPixels - reach.xPixels - 0.5f)));
      const int x1 = std::min(widthPixels - 1, static_cast<int>(std::floor(s.xPixels + reach.xPixels - 0.5f)));
      const BrushFrame frame(s);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
          if (frame.coversHalf(x + 0.5, y + 0.5)) {
            const std::size_t pixel = static_cast<std::size_t>(y) * widthPixels + x;
            map.strokeAt[pixel] = static_cast<std::int32_t>(s.strokeIndex);
            map.splatAt[pixel] = static_cast<std::int32_t>(index);
          }
    }
  });
  return map;
}

FrontStrokeChange frontStrokeChange(const FrontStrokeMap& before, const FrontStrokeMap& after) {
  if (before.widthPixels != after.widthPixels || before.heightPixels != after.heightPixels)
    throw ArgumentError("frontStrokeChange", "the maps are " + std::to_string(before.widthPixels) + "x" +
                        std::to_string(before.heightPixels) + " and " + std::to_string(after.widthPixels) + "x" +
                        std::to_string(after.heightPixels));
  FrontStrokeChange change;
  for (std::size_t i = 0; i < before.strokeAt.size(); ++i) {
    const std::int32_t a = before.strokeAt[i], b = after.strokeAt[i];
    if (a < 0 && b < 0) continue;
    ++change.paintedPixels;
    change.changedPixels += a != b;
  }
  return change;
}

}  // namespace overcoat
