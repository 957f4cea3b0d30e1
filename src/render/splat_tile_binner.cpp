#include "render/splat_tile_binner.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "render/brush_shape.h"

namespace overcoat {

namespace {

using TileFootprint = SplatTileBins::Footprint;

// floor for the pixel range of an image (|x| far below 2^31); std::floor is a libm call
// on x86-64's baseline instruction set, and this runs several times per splat.
inline int floorToInt(float x) {
  const int i = static_cast<int>(x);
  return i - (x < static_cast<float>(i));
}

// Pixels px whose centre px + 0.5 lies within [lo, hi], clamped to [0, size).
inline void pixelSpan(float lo, float hi, int size, int& first, int& last) {
  // Far off the image (or NaN): an empty span, without overflowing the conversion.
  if (!(hi >= 0.0f && lo <= static_cast<float>(size))) {
    first = 0;
    last = -1;
    return;
  }
  first = std::max(0, -floorToInt(0.5f - std::max(lo, -1.0f)));  // ceil(lo - 0.5)
  last = std::min(size - 1, floorToInt(std::min(hi, static_cast<float>(size) + 1.0f) - 0.5f));
}

// Bands of tile rows worked on in parallel (a few per thread, for balance).
constexpr int kBands = 32;

}  // namespace

SplatReach splatReach(const SplatInstance& s) {
  const float r = s.radiusPixels;
  SplatReach out;
  // The angle matters to the boxes only (trigonometry is most of this function's cost).
  float c = 0.0f, sn = 0.0f;
  const BrushShape shape = static_cast<BrushShape>(s.brushLayer);
  if (shape != BrushShape::RoundSoft && shape != BrushShape::RoundHard && shape != BrushShape::Bristle) {
    c = std::abs(std::cos(s.angleRadians));
    sn = std::abs(std::sin(s.angleRadians));
  }
  switch (shape) {
    case BrushShape::RoundSoft:  // 1 - smoothstep(0.3, 1, r): nothing at the rim
    case BrushShape::Bristle:    // the envelope 1 - smoothstep(0.55, 1, r)
      out.discPixels = r;
      out.xPixels = out.yPixels = r;
      break;
    case BrushShape::Flat: {     // a rounded box of half sizes 0.3 x 0.94 (brush units), plus half a pixel
      const float along = 0.30f * r + 0.5f, across = 0.94f * r + 0.5f;
      out.xPixels = c * along + sn * across;
      out.yPixels = sn * along + c * across;
      break;
    }
    case BrushShape::Square:     // the whole square, plus half a pixel
    default:                     // the tip images fill the square, their texture's box
      out.xPixels = out.yPixels = (c + sn) * (r + 0.5f);
      break;
    case BrushShape::RoundHard:  // the disc, anti-aliased over half a pixel outside
      out.discPixels = r + 0.5f;
      out.xPixels = out.yPixels = r + 0.5f;
      break;
  }
  // The compositor reads x with its 5 lowest mantissa bits holding the layer: up to 32 ulps
  // (2^-18 relative) to the left.
  const float truncation = std::abs(s.xPixels) * 0x1p-18f;
  out.xPixels += truncation;
  if (out.discPixels >= 0.0f) out.discPixels += truncation;
  return out;
}

void binSplatsIntoTiles(std::span<const SplatInstance> splats, int widthPixels, int heightPixels, SplatTileBins& bins) {
  binSplatsIntoTiles(splats, {}, widthPixels, heightPixels, bins);
}

void binSplatsIntoTiles(std::span<const SplatInstance> splats, std::span<const std::uint32_t> order, int widthPixels,
                        int heightPixels, SplatTileBins& bins) {
  const std::size_t count = order.empty() ? splats.size() : order.size();
  const int size = bins.tileSizePixels;
  bins.tilesAcross = (std::max(widthPixels, 0) + size - 1) / size;
  bins.tilesDown = (std::max(heightPixels, 0) + size - 1) / size;
  const std::size_t tiles = bins.tileCount();
  bins.tileStart.assign(tiles + 1, 0);
  bins.entries.clear();
  if (tiles == 0 || count == 0) return;

  std::vector<TileFootprint>& footprints = bins.footprints;
  footprints.assign(count, TileFootprint{});
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1 << 13), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const SplatInstance& s = order.empty() ? splats[i] : splats[order[i]];
      SplatReach reach = splatReach(s);
      // The tile compositor's brush axis is half precision: a brush may come out larger by
      // a part in 2^11, and an axis component below the smallest normal half shifts its
      // angle by as little; r / 1024 more covers both.
      const float pad = s.radiusPixels / 1024.0f;
      reach.xPixels += pad;
      reach.yPixels += pad;
      if (reach.discPixels >= 0.0f) reach.discPixels += pad;
      int px0, px1, py0, py1;
      pixelSpan(s.xPixels - reach.xPixels, s.xPixels + reach.xPixels, widthPixels, px0, px1);
      pixelSpan(s.yPixels - reach.yPixels, s.yPixels + reach.yPixels, heightPixels, py0, py1);
      if (px1 < px0 || py1 < py0 || !(reach.xPixels >= 0.0f && reach.yPixels >= 0.0f)) continue;  // off the image (or NaN)
      footprints[i] = {px0 / size,       py0 / size,         px1 / size, py1 / size, s.xPixels, s.yPixels,
                       reach.discPixels, static_cast<std::uint32_t>(i)};
    }
  });

  // Bands of tile rows are binned in parallel, each owning its tiles. Each band first gets
  // the splats that reach it (nearest first), so that no band scans every splat.
  const int rowsPerBand = (bins.tilesDown + kBands - 1) / kBands;
  const int bands = (bins.tilesDown + rowsPerBand - 1) / rowsPerBand;
  std::vector<std::uint32_t>& bandStart = bins.bandStart;
  bandStart.assign(static_cast<std::size_t>(bands) + 1, 0);
  for (const TileFootprint& f : footprints)
    for (int b = f.y0 / rowsPerBand; f.x1 >= f.x0 && b <= f.y1 / rowsPerBand; ++b) ++bandStart[b + 1];
  for (int b = 0; b < bands; ++b) bandStart[b + 1] += bandStart[b];
  // Copies, not indices: each band then reads its footprints in order (an index into all
  // of them was a cache miss per splat).
  std::vector<TileFootprint>& bandFootprints = bins.bandFootprints;
  bandFootprints.resize(bandStart.back());
  {
    std::vector<std::uint32_t>& next = bins.cursor;
    next.assign(bandStart.begin(), bandStart.end() - 1);
    for (std::size_t k = count; k-- > 0;) {
      const TileFootprint& f = footprints[k];
      for (int b = f.y0 / rowsPerBand; f.x1 >= f.x0 && b <= f.y1 / rowsPerBand; ++b)
        bandFootprints[next[b]++] = f;
    }
  }
  if (!bins.keepWorkingStorage) std::vector<TileFootprint>().swap(footprints);
  // Visits, nearest splat first, every (tile, splat) pair whose tile row lies in band b and
  // whose tile holds a pixel centre within the splat's reach.
  const auto forEachInBand = [&](int b, auto&& visit) {
    const int row0 = b * rowsPerBand, row1 = std::min(bins.tilesDown, row0 + rowsPerBand) - 1;
    for (std::uint32_t j = bandStart[b]; j < bandStart[b + 1]; ++j) {
      const TileFootprint& f = bandFootprints[j];
      const int y0 = std::max(f.y0, row0), y1 = std::min(f.y1, row1);
      for (int ty = y0; ty <= y1; ++ty) {
        int x0 = f.x0, x1 = f.x1;
        if (f.discPixels >= 0.0f) {
          // The disc's chord over the row's pixel centres, at their nearest to its centre.
          const float rowLo = float(ty * size) + 0.5f, rowHi = float(std::min((ty + 1) * size, heightPixels)) - 0.5f;
          const float dy = std::max({rowLo - f.yPixels, f.yPixels - rowHi, 0.0f});
          const float halfChord = std::sqrt(std::max(f.discPixels * f.discPixels - dy * dy, 0.0f));
          int px0, px1;
          pixelSpan(f.xPixels - halfChord, f.xPixels + halfChord, widthPixels, px0, px1);
          if (px1 < px0) continue;
          x0 = std::max(x0, px0 / size);
          x1 = std::min(x1, px1 / size);
        }
        const std::size_t rowBase = static_cast<std::size_t>(ty) * static_cast<std::size_t>(bins.tilesAcross);
        for (int tx = x0; tx <= x1; ++tx) visit(rowBase + static_cast<std::size_t>(tx), f.splat);
      }
    }
  };
  // Count into tileStart[t + 1], sum, then place (each band owns its tiles' cursors).
  tbb::parallel_for(0, bands, [&](int b) { forEachInBand(b, [&](std::size_t t, std::uint32_t) { ++bins.tileStart[t + 1]; }); });
  for (std::size_t t = 0; t < tiles; ++t) bins.tileStart[t + 1] += bins.tileStart[t];
  bins.entries.resize(bins.tileStart[tiles]);
  std::vector<std::uint32_t>& cursor = bins.cursor;
  cursor.assign(bins.tileStart.begin(), bins.tileStart.end() - 1);
  tbb::parallel_for(0, bands, [&](int b) {
    forEachInBand(b, [&](std::size_t t, std::uint32_t k) { bins.entries[cursor[t]++] = k; });
  });
  if (!bins.keepWorkingStorage) std::vector<TileFootprint>().swap(bandFootprints);
}

}  // namespace overcoat
