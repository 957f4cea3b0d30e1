#pragma once
// An exact sphere's signed distance as a CanvasField: smooth everywhere but the centre, so
// finite differences of the stroke energy can be checked tightly.

#include "field/canvas_field.h"

namespace overcoat::test {

class AnalyticSphereField final : public CanvasField {
 public:
  AnalyticSphereField(Vec3 centre, double radius) : centre_(std::move(centre)), radius_(radius) {}

  FieldSample sample(const Vec3& p, FieldQueryHint* = nullptr) const override {
    const Vec3 v = p - centre_;
    const double r = v.norm();
    return {r - radius_, r > 0.0 ? Vec3(v / r) : Vec3::UnitZ()};
  }
  double levelDistanceBound(const Vec3&, double level, const FieldSample& s) const override {
    return std::abs(s.value - level);
  }
  Aabb bounds() const override { return {centre_ - Vec3::Constant(radius_), centre_ + Vec3::Constant(radius_)}; }

 private:
  Vec3 centre_;
  double radius_;
};

}  // namespace overcoat::test
