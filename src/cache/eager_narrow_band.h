#pragma once
// The eager alternative to the lazy cache: the proxy mesh's whole signed distance narrow
// band built at once with OpenVDB's tools::meshToSignedDistanceField, for comparison
// (overcoat compare, bench/cache_bench).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace overcoat {

struct EagerNarrowBand {
  double buildSeconds = 0.0;        // wall clock, all cores
  std::size_t bytes = 0;            // OpenVDB tree memory (leaves and internal nodes)
  std::size_t leaves = 0;
  std::uint64_t activeVoxels = 0;
  std::vector<double> probeValues;  // trilinear grid values at the probes, world units
};

// Builds the band of `mesh` (world units) on a FieldCache's voxel lattice (voxel (i,j,k) at
// voxelOriginWorld + voxelSize (i,j,k)), exteriorVoxels outside the surface and
// interiorVoxels inside. Samples the result at probesWorld. Throws ArgumentError for a
// non-positive voxel size or band width.
EagerNarrowBand buildEagerNarrowBand(const TriangleMesh& mesh, double voxelSize, const Vec3& voxelOriginWorld,
                                     double exteriorVoxels, double interiorVoxels,
                                     const std::vector<Vec3>& probesWorld = {});

}  // namespace overcoat
