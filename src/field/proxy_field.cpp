#include "field/proxy_field.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace overcoat {

ProxyField::ProxyField(TriangleMesh mesh)
    : distance_(std::make_unique<MeshDistance>(std::move(mesh))),
      // Until strokes say otherwise, a cell of 1/32 of the proxy's diagonal.
      index_(std::max(distance_->bounds().diagonal() / 32.0, 1e-9)) {}

FieldSample ProxyField::sampleProxy(const Vec3& p, FieldQueryHint* hint) const {
  const MeshDistanceResult r = distance_->query(p, hint && hint->valid ? hint->lastTriangle : MeshDistance::kNoTriangle);
  if (hint) {
    hint->lastPointWorld = p;
    hint->lastUnsignedDistance = std::abs(r.signedDistance);
    hint->lastTriangle = r.triangle;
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
  const double slope = distance_->slopeBound();
  if (sculpts_.empty()) return gap / slope;
  const SculptStepBound b = index_.stepBound(p, sculpts_, gap);
  // Eq. 9: inside supports divide by the Lipschitz constant of f; and never step into a
  // support not yet accounted for.
  return std::min(gap / (slope + b.lipschitz), b.supportDistance);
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
  serials_.push_back(nextSerial_++);
  revision_.fetch_add(1, std::memory_order_acq_rel);
  // Re-fit the grid to the strokes' radii whenever their number doubles (amortised O(1)).
  if (sculpts_.size() >= 8 && sculpts_.size() >= 2 * indexedAtFit_) reindex();
  return sculpts_.size() - 1;
}

SculptStroke ProxyField::removeLastSculpt() {
  if (sculpts_.empty()) throw ArgumentError("ProxyField::removeLastSculpt", "there is no sculpt stroke");
  SculptStroke last = std::move(sculpts_.back());
  sculpts_.pop_back();
  serials_.pop_back();
  revision_.fetch_add(1, std::memory_order_acq_rel);
  reindex();
  return last;
}

void ProxyField::reindex() {
  // Cells of about two sculpt radii keep the candidates per query near the number of
  // supports that actually overlap there.
  const double diag = std::max(distance_->bounds().diagonal(), 1e-9);
  double meanRadius = 0.0;
  for (const SculptStroke& s : sculpts_) meanRadius += s.radius;
  const double cell = sculpts_.empty() ? diag / 32.0
                                       : std::clamp(2.0 * meanRadius / static_cast<double>(sculpts_.size()),
                                                    diag / 4096.0, diag / 8.0);
  index_ = SculptIndex(cell);
  indexedAtFit_ = sculpts_.size();
  sculptBounds_ = Aabb();
  for (std::size_t i = 0; i < sculpts_.size(); ++i) {
    index_.add(static_cast<std::uint32_t>(i), sculpts_[i]);
    sculptBounds_.extend(sculpts_[i].supportBounds());
  }
}

}  // namespace overcoat
