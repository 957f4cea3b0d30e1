#pragma once
// Shared set-up of the cache tests: exact fields of the test meshes and cache options
// coarse enough that fills stay quick.

#include <cmath>
#include <memory>
#include <string>

#include "cache/field_cache.h"
#include "test_meshes.h"

namespace overcoat::test {

inline std::unique_ptr<ProxyField> loadTestField(const std::string& name) {
  return std::make_unique<ProxyField>(loadTestMesh(name));
}

// Options with a voxel of 1/`across` of the proxy's bbox diagonal (the default is 1/256).
inline FieldCacheOptions optionsAcross(const ProxyField& field, double across) {
  FieldCacheOptions o;
  o.voxelSize = field.meshDistance().bounds().diagonal() / across;
  return o;
}

// Does the trilinear cell holding pWorld have a corner inside `leaf`'s voxel box?
inline bool leafHoldsCornerOf(const FieldCache& cache, const CachedLeaf& leaf, const Vec3& pWorld) {
  const double h = cache.voxelSize();
  const Vec3 u = (pWorld - cache.voxelOriginWorld()) / h;
  for (int n = 0; n < 8; ++n) {
    const Vec3 corner = cache.voxelOriginWorld() + h * Vec3(std::floor(u.x()) + (n >> 2), std::floor(u.y()) + ((n >> 1) & 1),
                                                            std::floor(u.z()) + (n & 1));
    if (leaf.voxelCentresWorld.expanded(1e-9 * h).contains(corner)) return true;
  }
  return false;
}

// Stops work after its first `steps` asks.
class StopAfterSteps : public Interrupter {
 public:
  explicit StopAfterSteps(std::size_t steps) : left_(steps) {}
  bool wasInterrupted(int) override { return left_ == 0 || --left_ == 0; }

 private:
  std::size_t left_;
};

// fillBands from `seeds`, stopped after `maxWaves` waves; returns the leaves resident then.
inline std::size_t fillBandsForWaves(FieldCache& cache, const std::vector<Vec3>& seeds, std::size_t maxWaves) {
  StopAfterSteps stop(maxWaves);
  try {
    cache.fillBands(seeds, &stop);
  } catch (const InterruptedError&) {
  }
  return cache.stats().leavesResident;
}

// fillBands from the proxy's vertices, stopped after `maxWaves` waves (the bands of the test
// meshes are complete after a few): a bound on what fillBands may cost in the tests that only
// need the band filled. Returns the leaves resident then.
inline std::size_t fillBandsFromVertices(FieldCache& cache, std::size_t maxWaves = 6) {
  return fillBandsForWaves(cache, cache.exact().meshDistance().mesh().vertices, maxWaves);
}

// A point on the proxy surface: the centroid of triangle t (world units).
inline Vec3 surfacePoint(const ProxyField& field, std::size_t t) {
  const TriangleMesh& m = field.meshDistance().mesh();
  return (m.corner(t, 0) + m.corner(t, 1) + m.corner(t, 2)) / 3.0;
}

}  // namespace overcoat::test
