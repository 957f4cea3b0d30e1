#pragma once
// Axis-aligned bounding box in whatever space its points are in (world units by default).

#include <algorithm>
#include <limits>

#include "geometry/vec3.h"

namespace overcoat {

struct Aabb {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());

  bool empty() const { return (lo.array() > hi.array()).any(); }
  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Aabb& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  Vec3 center() const { return 0.5 * (lo + hi); }
  Vec3 extent() const { return hi - lo; }
  double diagonal() const { return empty() ? 0.0 : extent().norm(); }
  // The box grown by `margin` on every side.
  Aabb expanded(double margin) const {
    return {lo - Vec3::Constant(margin), hi + Vec3::Constant(margin)};
  }
  // The box scaled about its centre by `factor` (1.5 gives "1.5x the bounding box").
  Aabb scaled(double factor) const {
    const Vec3 c = center(), h = 0.5 * factor * extent();
    return {c - h, c + h};
  }
  // True when the boxes share a point (closed boxes).
  bool intersects(const Aabb& o) const { return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all(); }
  bool contains(const Vec3& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
  // Euclidean distance from p to the box; 0 inside.
  double distance(const Vec3& p) const {
    const Vec3 d = (lo - p).cwiseMax(p - hi).cwiseMax(Vec3::Zero());
    return d.norm();
  }
};

}  // namespace overcoat
