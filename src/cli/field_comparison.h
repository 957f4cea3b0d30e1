#pragma once
// The sparse cache against the exact field of one proxy in the band around a level: error,
// sign flips, speed, and memory and fill time against the same band built eagerly by
// OpenVDB. `overcoat compare` prints it; the Python module's overcoat.compare returns it.

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "field/proxy_field.h"

namespace overcoat::cli {

struct FieldComparisonOptions {
  double voxelWorld = 0.0;  // world units; 0: the cache's default
  double bandVoxels = 3.0;  // band half-width around the level, voxels
  double level = 0.0;       // field units
  long long samples = 10000;
  std::uint64_t seed = 1;
};

// Throws ArgumentError naming the flag (--voxel, --band, --level, --samples) for a value
// out of range; the voxel size is checked only when given.
void checkFieldComparisonOptions(const FieldComparisonOptions& options, bool voxelGiven);

// Compares the cache of `field` with `field` itself, as `overcoat compare --json` prints it
// ("source" and "proxy" name where the field came from). Checks the options first (above,
// and the voxel count across the proxy); voxelGiven: options.voxelWorld was chosen, else
// the cache's default is used. `onPhase(k)` is called after each of its six
// phases (k = 1..6) when given.
nlohmann::json compareFields(const ProxyField& field, const std::string& source, const std::string& proxyName,
                             const FieldComparisonOptions& options, bool voxelGiven,
                             const std::function<void(int)>& onPhase = {});

}  // namespace overcoat::cli
