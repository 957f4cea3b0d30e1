// The tile compositor's CPU binning against a brute force over every pixel of every tile,
// and the reach it bins by against the brush masks' own coverage.
#include "render/splat_tile_binner.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "render/brush_shape.h"
#include "render/brush_textures.h"

namespace overcoat {
namespace {

std::vector<SplatInstance> randomSplats(int count, int w, int h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  std::vector<SplatInstance> out;
  for (int i = 0; i < count; ++i) {
    SplatInstance s;
    // Some wholly off the image, some across its edges, one in fifty bigger than the image.
    s.xPixels = -40.0f + (w + 80.0f) * u01(rng);
    s.yPixels = -40.0f + (h + 80.0f) * u01(rng);
    s.radiusPixels = i % 50 == 7 ? 0.8f * w : 0.2f + 12.0f * u01(rng) * u01(rng);
    s.angleRadians = 6.2831853f * u01(rng);
    s.brushLayer = static_cast<std::uint32_t>(i % kBrushShapeCount);
    out.push_back(s);
  }
  return out;
}

}  // namespace

// Brush coverage of splat s at the centre of pixel (px, py), from the mask formulas
// (brush_textures.h), with the brush coordinates the shaders use.
double coverageAt(const SplatInstance& s, int px, int py, const std::array<BristleWave, 3>& waves) {
  const double dx = px + 0.5 - s.xPixels, dy = py + 0.5 - s.yPixels, r = s.radiusPixels;
  const double c = std::cos(s.angleRadians), sn = std::sin(s.angleRadians);
  return brushCoverage(static_cast<BrushShape>(s.brushLayer), (dx * c + dy * sn) / r, (-dx * sn + dy * c) / r, 1.0 / r,
                       waves);
}

TEST_CASE("Every tile lists, nearest first, every splat that covers one of its pixels, and few more", "[render]") {
  // An image whose sides are not multiples of the tile, so the last row and column are partial.
  const int w = 97, h = 61;
  const std::vector<SplatInstance> splats = randomSplats(600, w, h, 7);
  SplatTileBins bins;
  binSplatsIntoTiles(splats, w, h, bins);
  REQUIRE(bins.tilesAcross == 25);
  REQUIRE(bins.tilesDown == 16);
  REQUIRE(bins.tileStart.size() == bins.tileCount() + 1);
  REQUIRE(bins.tileStart.back() == bins.entries.size());

  // Brute force: which (tile, splat) pairs have a pixel the splat's mask covers.
  const std::array<BristleWave, 3> waves = bristleWaves(kDefaultBrushSeed);
  std::vector<std::vector<bool>> needed(bins.tileCount(), std::vector<bool>(splats.size(), false));
  std::size_t neededPairs = 0;
  for (std::size_t k = 0; k < splats.size(); ++k)
    for (int py = 0; py < h; ++py)
      for (int px = 0; px < w; ++px) {
        if (coverageAt(splats[k], px, py, waves) <= 0.0) continue;
        auto&& pair = needed[static_cast<std::size_t>(px / 4 + bins.tilesAcross * (py / 4))][k];
        neededPairs += !pair;
        pair = true;
      }

  std::size_t missing = 0, outOfOrder = 0;
  for (std::size_t t = 0; t < bins.tileCount(); ++t) {
    std::vector<bool> listed(splats.size(), false);
    for (std::uint32_t e = bins.tileStart[t]; e < bins.tileStart[t + 1]; ++e) {
      REQUIRE(bins.entries[e] < splats.size());
      listed[bins.entries[e]] = true;
      // Nearest (last drawn) first, each once.
      if (e > bins.tileStart[t] && bins.entries[e] >= bins.entries[e - 1]) ++outOfOrder;
    }
    for (std::size_t k = 0; k < splats.size(); ++k) missing += needed[t][k] && !listed[k];
  }
  CHECK(missing == 0);
  CHECK(outOfOrder == 0);
  // The scene is dense enough that real lists were compared, and the bins are tight: a
  // tile a splat's disc or box reaches without covering a pixel centre adds a little (tiny
  // splats between pixel centres, the corners of rotated flat and square brushes).
  CHECK(neededPairs > 4 * bins.tileCount());
  // Against the tiles of each splat's bounding square (what binning by the brush radius alone
  // would list).
  std::size_t squarePairs = 0;
  for (const SplatInstance& s : splats) {
    const float reach = std::max(s.radiusPixels + 0.5f, splatReach(s).xPixels);
    const auto span = [&](float c, int size) {
      const int first = std::max(0, int(std::ceil(c - reach - 0.5f))), last = std::min(size - 1, int(std::floor(c + reach - 0.5f)));
      return last < first ? 0 : last / 4 - first / 4 + 1;
    };
    squarePairs += std::size_t(span(s.xPixels, w)) * std::size_t(span(s.yPixels, h));
  }
  INFO("entries " << bins.entries.size() << ", needed " << neededPairs << ", bounding squares " << squarePairs);
  CHECK(bins.entries.size() * 10 <= squarePairs * 8);
  CHECK(bins.entries.size() * 10 <= neededPairs * 16);

  // Storage is reused: binning nothing leaves empty tiles, not the old lists.
  binSplatsIntoTiles({}, w, h, bins);
  CHECK(bins.entries.empty());
  CHECK(bins.tileStart.back() == 0);
}

TEST_CASE("No brush mask covers a pixel centre beyond the reach the splats are binned by", "[render]") {
  const std::array<BristleWave, 3> waves = bristleWaves(kDefaultBrushSeed);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  int sampled = 0, coveredInside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    SplatInstance s;
    s.radiusPixels = static_cast<float>(0.3 + 20.0 * u01(rng));
    s.angleRadians = static_cast<float>(6.2831853 * u01(rng));
    s.brushLayer = static_cast<std::uint32_t>(trial % kBrushShapeCount);
    const SplatReach reach = splatReach(s);
    const double box = std::max(reach.xPixels, reach.yPixels) + 3.0;
    for (int k = 0; k < 200; ++k) {
      s.xPixels = static_cast<float>((2.0 * u01(rng) - 1.0) * box);
      s.yPixels = static_cast<float>((2.0 * u01(rng) - 1.0) * box);
      // The pixel at the origin: its centre is (0.5, 0.5).
      const double dx = 0.5 - s.xPixels, dy = 0.5 - s.yPixels;
      const double coverage = coverageAt(s, 0, 0, waves);
      const bool outside = std::abs(dx) > reach.xPixels || std::abs(dy) > reach.yPixels ||
                           (reach.discPixels >= 0.0f && std::hypot(dx, dy) > reach.discPixels);
      if (outside) {
        INFO("shape " << s.brushLayer << ", radius " << s.radiusPixels << ", offset " << dx << ", " << dy);
        CHECK(coverage == 0.0);
        ++sampled;
      } else {
        coveredInside += coverage > 0.0;
      }
    }
  }
  CHECK(sampled > 10000);
  CHECK(coveredInside > 1000);  // the reach is not vacuous: masks do cover within it
}

TEST_CASE("Binning through an order bins the splats as a copy in that order would", "[render]") {
  const int w = 97, h = 61;
  const std::vector<SplatInstance> splats = randomSplats(600, w, h, 11);
  std::vector<std::uint32_t> order(400);
  std::mt19937 rng(3);
  for (std::uint32_t& k : order) k = static_cast<std::uint32_t>(rng() % splats.size());  // repeats, and some never
  std::vector<SplatInstance> copy;
  for (const std::uint32_t k : order) copy.push_back(splats[k]);
  SplatTileBins viaOrder, viaCopy;
  binSplatsIntoTiles(splats, order, w, h, viaOrder);
  binSplatsIntoTiles(copy, w, h, viaCopy);
  CHECK(viaOrder.tileStart == viaCopy.tileStart);
  CHECK(viaOrder.entries == viaCopy.entries);
  CHECK(!viaOrder.entries.empty());
  // An empty order is the splats as they are.
  SplatTileBins asTheyAre;
  binSplatsIntoTiles(splats, {}, w, h, asTheyAre);
  binSplatsIntoTiles(splats, w, h, viaCopy);
  CHECK(asTheyAre.entries == viaCopy.entries);
  // Freeing the working storage as it goes bins the same.
  SplatTileBins freeing;
  freeing.keepWorkingStorage = false;
  binSplatsIntoTiles(splats, order, w, h, freeing);
  CHECK(freeing.tileStart == viaOrder.tileStart);
  CHECK(freeing.entries == viaOrder.entries);
  CHECK(freeing.footprints.capacity() == 0);
  CHECK(freeing.bandFootprints.capacity() == 0);
}

}  // namespace overcoat
