#include "field/proxy_field.h"

#include <cmath>

#include "util/error.h"

namespace overcoat {

ProxyField::ProxyField(TriangleMesh mesh)
    : distance_(std::make_unique<MeshDistance>(std::move(mesh))),
      // A cell of 1/32 of the proxy's diagonal: sculpt radii are a few percent of it.
      index_(std::max(distance_->bounds().diagonal() / 32.0, 1e-9)) {}

FieldSample ProxyField::sampleProxy(const Vec3& p, FieldQueryHint* hint) const {
  double upper = std::numeric_limits<double>::infinity();
  if (hint && hint->valid) upper = hint->lastUnsignedDistance + (p - hint->lastPointWorld).norm();
  const MeshDistanceResult r = distance_->query(p, upper);
  if (hint) {
    hint->lastPointWorld = p;
    hint->lastUnsignedDistance = std::abs(r.signedDistance);
    hint->valid = true;
  }
  return {r.signedDistance, r.gradient};
}

FieldSample ProxyField::sample(const Vec3& p, FieldQueryHint* hint) const {
  FieldSample s = sampleProxy(p, hint);
  if (sculpts_.empty()) return s;
  const SculptEvaluation e = index_.evaluate(p, sculpts_);
  s.value -= e.value;
  s.gradient -= e.gradient;
  return s;
}

double ProxyField::levelDistanceBound(const Vec3& p, double level, const FieldSample& s) const {
  const double gap = std::abs(s.value - level);
  if (sculpts_.empty()) return gap;
  const SculptStepBound b = index_.stepBound(p, sculpts_);
  // Eq. 9: inside supports divide by the Lipschitz constant of f; and never step into a
  // support not yet accounted for.
  return std::min(gap / (1.0 + b.lipschitz), b.supportDistance);
}

Aabb ProxyField::bounds() const {
  Aabb b = distance_->bounds();
  if (!sculpts_.empty()) b.extend(sculptBounds_);
  return b;
}

double ProxyField::amplitudeForHeight(const std::vector<Vec3>& centerline, double height) const {
  if (centerline.empty() || !std::isfinite(height)) return 0.0;
  double sum = 0.0;
  for (const Vec3& p : centerline) {
    const FieldSample s = sample(p);
    const double g = s.gradient.norm();
    const Vec3 dir = g > 0.0 ? Vec3(s.gradient / g) : Vec3::UnitZ();
    sum += sample(p + height * dir).value - s.value;
  }
  return sum / static_cast<double>(centerline.size());
}

std::size_t ProxyField::addSculpt(SculptStroke stroke) {
  index_.add(static_cast<std::uint32_t>(sculpts_.size()), stroke);
  sculptBounds_.extend(stroke.supportBounds());
  sculpts_.push_back(std::move(stroke));
  return sculpts_.size() - 1;
}

SculptStroke ProxyField::removeLastSculpt() {
  if (sculpts_.empty()) throw ArgumentError("ProxyField::removeLastSculpt", "there is no sculpt stroke");
  SculptStroke last = std::move(sculpts_.back());
  sculpts_.pop_back();
  reindex();
  return last;
}

void ProxyField::reindex() {
  index_.clear();
  sculptBounds_ = Aabb();
  for (std::size_t i = 0; i < sculpts_.size(); ++i) {
    index_.add(static_cast<std::uint32_t>(i), sculpts_[i]);
    sculptBounds_.extend(sculpts_[i].supportBounds());
  }
}

}  // namespace overcoat
