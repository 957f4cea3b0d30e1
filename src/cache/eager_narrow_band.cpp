#include "cache/eager_narrow_band.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>

#include <chrono>
#include <cmath>

#include "util/error.h"

namespace overcoat {

EagerNarrowBand buildEagerNarrowBand(const TriangleMesh& mesh, double voxelSize, const Vec3& origin,
                                     double exteriorVoxels, double interiorVoxels, const std::vector<Vec3>& probes) {
  if (!(voxelSize > 0.0) || !std::isfinite(voxelSize))
    throw ArgumentError("buildEagerNarrowBand", "voxel size must be positive and finite");
  if (!(exteriorVoxels > 0.0) || !(interiorVoxels > 0.0) || !std::isfinite(exteriorVoxels) ||
      !std::isfinite(interiorVoxels))
    throw ArgumentError("buildEagerNarrowBand", "band widths must be positive and finite (voxels)");
  std::vector<openvdb::Vec3s> points;
  points.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) points.emplace_back(float(v.x()), float(v.y()), float(v.z()));
  std::vector<openvdb::Vec3I> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  const std::vector<openvdb::Vec4I> quads;
  const openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(voxelSize);
  xform->postTranslate(openvdb::Vec3d(origin.x(), origin.y(), origin.z()));

  EagerNarrowBand result;
  const auto start = std::chrono::steady_clock::now();
  const openvdb::FloatGrid::Ptr grid = openvdb::tools::meshToSignedDistanceField<openvdb::FloatGrid>(
      *xform, points, triangles, quads, float(exteriorVoxels), float(interiorVoxels));
  result.buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.bytes = grid->memUsage();
  result.leaves = grid->tree().leafCount();
  result.activeVoxels = grid->activeVoxelCount();

  openvdb::tools::GridSampler<openvdb::FloatGrid, openvdb::tools::BoxSampler> sampler(*grid);
  result.probeValues.reserve(probes.size());
  for (const Vec3& p : probes) result.probeValues.push_back(sampler.wsSample(openvdb::Vec3d(p.x(), p.y(), p.z())));
  return result;
}

}  // namespace overcoat
