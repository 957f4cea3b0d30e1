#include "embed/patched_cache_field.h"

#include <algorithm>

namespace overcoat {

PatchedCacheField::PatchedCacheField(const FieldCache& cache, std::vector<Vec3> centres, double radius)
    : cache_(cache), centres_(std::move(centres)), radius2_(radius * radius) {}

bool PatchedCacheField::patched(const Vec3& p) const {
  // A stroke's handful of points: a scan costs less than one exact sample.
  return std::any_of(centres_.begin(), centres_.end(), [&](const Vec3& c) { return (p - c).squaredNorm() <= radius2_; });
}

FieldSample PatchedCacheField::sample(const Vec3& p, FieldQueryHint* hint) const {
  return patched(p) ? cache_.exact().sample(p, hint) : cache_.sample(p, hint);
}

double PatchedCacheField::levelDistanceBound(const Vec3& p, double level, const FieldSample& s) const {
  return std::min(cache_.levelDistanceBound(p, level, s), cache_.exact().levelDistanceBound(p, level, s));
}

}  // namespace overcoat
