#include <catch2/catch.hpp>

#include "render/brush_textures.h"

using namespace overcoat;

TEST_CASE("Brush textures are deterministic and shaped as named", "[render][brushes]") {
  const int n = 64;
  const std::vector<BrushTexture> a = makeBrushTextures(n), b = makeBrushTextures(n);
  REQUIRE(a.size() == static_cast<std::size_t>(kBrushShapeCount));
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i].coverage == b[i].coverage);

  const BrushTexture& soft = a[static_cast<int>(BrushShape::RoundSoft)];
  const BrushTexture& hard = a[static_cast<int>(BrushShape::RoundHard)];
  const BrushTexture& flat = a[static_cast<int>(BrushShape::Flat)];
  const BrushTexture& square = a[static_cast<int>(BrushShape::Square)];
  const int c = n / 2;
  for (const BrushTexture* t : {&soft, &hard, &flat, &square}) {
    CHECK(t->at(c, c) == 1.0);
    CHECK(t->at(0, 0) == (t == &square ? 1.0 : 0.0));
  }
  // Soft falls off gradually along a radius; hard stays full almost to its rim.
  CHECK(soft.at(c + n / 4, c) < 0.9);
  CHECK(soft.at(c + n / 4, c) > 0.3);
  CHECK(hard.at(c + n / 2 - 3, c) == 1.0);
  CHECK(hard.at(n - 1, c + n / 4) == 0.0);  // outside the unit disc
  CHECK(hard.at(n - 4, n - 4) == 0.0);
  // Flat: narrow along the stroke (u, the column), full across it (v, the row).
  CHECK(flat.at(c + n / 4, c) == 0.0);
  CHECK(flat.at(c, c + n / 4 + n / 8) == 1.0);

  // Bristle: streaks across v, so a column through the centre varies; another seed differs.
  const BrushTexture& bristle = a[static_cast<int>(BrushShape::Bristle)];
  double lo = 1.0, hi = 0.0;
  for (int j = n / 4; j < 3 * n / 4; ++j) {
    lo = std::min(lo, bristle.at(c, j));
    hi = std::max(hi, bristle.at(c, j));
  }
  CHECK(hi > 0.8);
  CHECK(lo < 0.7);
  CHECK(makeBrushTexture(BrushShape::Bristle, n, 2).coverage != bristle.coverage);
  CHECK(makeBrushTexture(BrushShape::Bristle, n, 1).coverage == bristle.coverage);
  CHECK_THROWS(makeBrushTexture(BrushShape::RoundHard, 4));
}

TEST_CASE("Brush shape names, including the input script's", "[render][brushes]") {
  CHECK(parseBrushShape("round") == BrushShape::RoundHard);
  CHECK(parseBrushShape("soft") == BrushShape::RoundSoft);
  CHECK(parseBrushShape("square") == BrushShape::Square);
  for (int s = 0; s < kBrushShapeCount; ++s)
    CHECK(parseBrushShape(brushShapeName(static_cast<BrushShape>(s))) == static_cast<BrushShape>(s));
  CHECK_FALSE(parseBrushShape("star").has_value());
}
