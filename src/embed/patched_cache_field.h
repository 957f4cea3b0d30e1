#pragma once
// The cache, answered by the exact field near given points. A stroke whose cross-check
// found the cache's error over its tolerance at a few points is polished on this field: the
// points that need it are optimised on the exact field, the rest keep the cache's answers,
// which are within the tolerance there. On a heavily sculpted canvas an exact sample costs
// tens of the cache's, so the polish pays for the few points only.

#include <vector>

#include "cache/field_cache.h"

namespace overcoat {

class PatchedCacheField final : public CanvasField {
 public:
  // Queries within radiusWorld of any of patchCentresWorld go to cache.exact().
  PatchedCacheField(const FieldCache& cache, std::vector<Vec3> patchCentresWorld, double radiusWorld);

  FieldSample sample(const Vec3& pWorld, FieldQueryHint* hint = nullptr) const override;
  // The smaller of the two fields' bounds.
  double levelDistanceBound(const Vec3& pWorld, double level, const FieldSample& s) const override;
  Aabb bounds() const override { return cache_.bounds(); }

  // Whether pWorld is answered by the exact field.
  bool patched(const Vec3& pWorld) const;

 private:
  const FieldCache& cache_;
  std::vector<Vec3> centres_;
  double radius2_;
};

}  // namespace overcoat
