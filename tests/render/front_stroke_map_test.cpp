#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "render/brush_textures.h"
#include "render/front_stroke_map.h"
#include "util/error.h"

using namespace overcoat;

namespace {

SplatInstance disc(float x, float y, float r, std::uint32_t stroke, BrushShape shape = BrushShape::RoundHard) {
  SplatInstance s;
  s.xPixels = x;
  s.yPixels = y;
  s.radiusPixels = r;
  s.brushLayer = static_cast<std::uint32_t>(shape);
  s.strokeIndex = stroke;
  return s;
}

// The brute force: every pixel asks every splat, nearest first, with its own brush frame.
std::vector<std::int32_t> bruteFront(const std::vector<SplatInstance>& splats, const std::vector<std::uint32_t>& order,
                                     int w, int h) {
  const auto waves = bristleWaves(kDefaultBrushSeed);
  std::vector<std::int32_t> out(static_cast<std::size_t>(w) * h, -1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (auto it = order.rbegin(); it != order.rend(); ++it) {
        const SplatInstance& s = splats[*it];
        const double px = x + 0.5 - s.xPixels, py = y + 0.5 - s.yPixels;
        // Brush axis along the angle; u along it, v across, in radii.
        const double u = (px * std::cos(s.angleRadians) + py * std::sin(s.angleRadians)) / s.radiusPixels;
        const double v = (py * std::cos(s.angleRadians) - px * std::sin(s.angleRadians)) / s.radiusPixels;
        const bool covers = s.brushLayer >= kBrushShapeCount
                                ? std::hypot(u, v) <= 1.0
                                : brushCoverage(BrushShape(s.brushLayer), u, v, 1.0 / s.radiusPixels, waves) >= 0.5;
        if (covers) {
          out[static_cast<std::size_t>(y) * w + x] = static_cast<std::int32_t>(s.strokeIndex);
          break;
        }
      }
  return out;
}

}  // namespace

TEST_CASE("The front stroke is the last drawn splat covering a pixel at least half", "[render][popping]") {
  const std::vector<SplatInstance> splats = {disc(10, 10, 6, 0), disc(14, 10, 6, 1)};
  const FrontStrokeMap map = frontStrokeMap(splats, std::vector<std::uint32_t>{0, 1}, 32, 20);
  CHECK(map.strokeAt[10 * 32 + 5] == 0);   // only the first covers x = 5.5
  CHECK(map.strokeAt[10 * 32 + 12] == 1);  // both: the second is drawn last
  CHECK(map.splatAt[10 * 32 + 12] == 1);
  CHECK(map.strokeAt[10 * 32 + 25] == -1);  // neither
  const FrontStrokeMap swapped = frontStrokeMap(splats, std::vector<std::uint32_t>{1, 0}, 32, 20);
  CHECK(swapped.strokeAt[10 * 32 + 12] == 0);
  const FrontStrokeChange change = frontStrokeChange(map, swapped);
  CHECK(change.paintedPixels > 150);
  // The lens where both cover changes stroke; the rest stays.
  CHECK(change.changedPixels > 40);
  CHECK(change.changedPixels < change.paintedPixels / 2);
  CHECK(frontStrokeChange(map, map).changedPixels == 0);
  CHECK_THROWS_AS(frontStrokeChange(map, frontStrokeMap(splats, std::vector<std::uint32_t>{0, 1}, 31, 20)), ArgumentError);
}

TEST_CASE("The front stroke map agrees with a per-pixel brute force for every brush", "[render][popping]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> x(-8.0f, 104.0f), y(-8.0f, 72.0f), r(0.4f, 12.0f), a(0.0f, 6.3f);
  std::vector<SplatInstance> splats;
  for (std::uint32_t i = 0; i < 300; ++i) {
    SplatInstance s = disc(x(rng), y(rng), r(rng), i / 3, BrushShape(i % kBrushShapeCount));
    s.angleRadians = a(rng);
    if (i % 17 == 0) s.brushLayer = kBrushShapeCount + 2;  // a tip image: its disc
    splats.push_back(s);
  }
  std::vector<std::uint32_t> order(splats.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  const int w = 96, h = 64;  // four bands of 16 rows
  const FrontStrokeMap map = frontStrokeMap(splats, order, w, h);
  const std::vector<std::int32_t> brute = bruteFront(splats, order, w, h);
  std::size_t painted = 0, differ = 0;
  for (std::size_t i = 0; i < brute.size(); ++i) {
    painted += brute[i] >= 0;
    differ += brute[i] != map.strokeAt[i];
    if (map.splatAt[i] >= 0) CHECK(splats[map.splatAt[i]].strokeIndex == std::uint32_t(map.strokeAt[i]));
  }
  CHECK(painted > 2000);
  CHECK(differ == 0);
}
