#pragma once
// Export of a cached canvas band as an OpenVDB level set file that Blender, Houdini and
// every OpenVDB reader open.

#include <cstdint>
#include <string>

#include "cache/field_cache.h"

namespace overcoat {

struct LevelSetExportOptions {
  double level = 0.0;                // field units: the exported surface is f = level
  std::string gridName = "surface";  // Houdini's and Blender's usual name for an SDF grid
};

struct LevelSetExportReport {
  std::uint64_t activeVoxels = 0;  // voxels within the band (|f - level| <= band half-width)
  std::size_t leaves = 0;
  std::size_t fileBytes = 0;
};

// Writes the cache's filled leaves as a FloatGrid of class GRID_LEVEL_SET: values f - level
// (world units) where within the cache's band half-width, inactive +-background beyond it,
// inside regions sign-flood-filled. Fill the band first (FieldCache::fillBands). Written
// atomically: a temp file beside `path`, then rename. Throws IoError naming the file.
LevelSetExportReport writeLevelSetVdb(const FieldCache& cache, const std::string& path,
                                      const LevelSetExportOptions& options = {});

}  // namespace overcoat
