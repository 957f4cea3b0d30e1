#pragma once
// Bins splats into square image tiles for the tile compositor (splat_renderer.h): for every
// tile, the splats that can touch one of its pixels, nearest first. The splats come in
// drawing order (back to front), as SplatRenderer receives them.
//
// A splat touches the pixels whose centres lie in its mask's support (where its coverage
// can be above zero; the formulas of brush_textures.h): a disc for the round brushes, a box
// for the others. A tile lists the splat when one of its pixel centres lies in that disc, or
// in the box's bounding rectangle, grown by a part in 1024 of the radius (the compositor's
// half-precision brush axis).

#include <cstdint>
#include <span>
#include <vector>

#include "render/splat.h"

namespace overcoat {

struct SplatTileBins {
  int tileSizePixels = 4;          // llvmpipe shades 4x4-pixel blocks
  int tilesAcross = 0, tilesDown = 0;
  // Tile (tx, ty) is tile tx + tilesAcross * ty, tx right and ty down in image pixels
  // (origin top-left). Its splats are entries[tileStart[t] .. tileStart[t + 1]), as indices
  // into the splats binned, nearest (last drawn) first.
  std::vector<std::uint32_t> tileStart;
  std::vector<std::uint32_t> entries;

  std::size_t tileCount() const { return static_cast<std::size_t>(tilesAcross) * static_cast<std::size_t>(tilesDown); }

  // Working storage, kept from frame to frame (fresh memory costs a page fault per page).
  struct Footprint {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive bounding tiles; x1 < x0: off the image
    float xPixels = 0, yPixels = 0;
    float discPixels = -1.0f;              // round brushes: the disc's radius; otherwise < 0
    std::uint32_t splat = 0;               // its index in the splats binned
  };
  std::vector<Footprint> footprints, bandFootprints;  // per splat; per band of tile rows, nearest first
  std::vector<std::uint32_t> bandStart, cursor;
  // False: each piece of working storage is freed as soon as binning is past it (a single
  // frame of a huge painting peaks lower), instead of kept for the next frame.
  bool keepWorkingStorage = true;
};

// Where splat s may cover pixels, image pixels from its centre: no pixel centre farther than
// (xPixels, yPixels) in x or y gets any of its coverage, nor one farther than discPixels
// when that is >= 0 (the round brushes).
struct SplatReach {
  float xPixels = 0, yPixels = 0;
  float discPixels = -1.0f;
};
SplatReach splatReach(const SplatInstance& s);

// Bins splats at(0), at(1), ... (back to front) into tiles of `bins.tileSizePixels` over a
// widthPixels x heightPixels image, reusing bins' storage. Runs in parallel over bands of
// tile rows; each tile's order is the same as a serial pass would give.
void binSplatsIntoTiles(std::span<const SplatInstance> splats, int widthPixels, int heightPixels, SplatTileBins& bins);
// The same for splats[order[0]], splats[order[1]], ... (an empty order: splats as they
// are), without a copy of them in that order; entries index the order.
void binSplatsIntoTiles(std::span<const SplatInstance> splats, std::span<const std::uint32_t> order, int widthPixels,
                        int heightPixels, SplatTileBins& bins);

}  // namespace overcoat
