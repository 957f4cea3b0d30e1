#pragma once
// Reading OpenVDB files back: what they hold, and the values of a float grid at points.
// For tests of the export and for tools that check files before handing them on.

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/vec3.h"

namespace overcoat {

struct VdbGridSummary {
  std::string name;
  std::string gridClass;   // "level set", "fog volume", ... as OpenVDB names it
  std::string valueType;   // "float", ...
  double voxelSize = 0.0;  // world units (uniform linear transforms only, else 0)
  double background = 0.0; // float grids only
  std::uint64_t activeVoxels = 0;
  std::size_t leaves = 0;
};

// Every grid in the file. Throws IoError when the file cannot be opened or read.
std::vector<VdbGridSummary> readVdbGridSummaries(const std::string& path);

// Trilinear values of float grid `gridName` at pointsWorld (world units); inactive regions
// give their stored (sign-filled) background. Throws IoError, or FormatError when there is
// no float grid of that name.
std::vector<double> sampleVdbGrid(const std::string& path, const std::string& gridName,
                                  const std::vector<Vec3>& pointsWorld);

}  // namespace overcoat
