#include "render/stroke_ribbons.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace overcoat {

namespace {

// Any unit vector normal to `v` (unit).
Vec3 anyNormal(const Vec3& v) {
  const Vec3 axis = std::abs(v.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return v.cross(axis).normalized();
}

// Unit direction across the stroke at a point with unit tangent `t`: gradient x tangent,
// else painting ray x tangent, else any normal of the tangent.
Vec3 acrossAt(const Vec3& t, const Vec3& gradient, const Vec3& ray) {
  // Below this sine of the angle to the tangent a direction is taken as along the stroke.
  constexpr double kMinSine = 0.2;
  const double g = gradient.norm(), r = ray.norm();
  if (g > 0.0) {
    const Vec3 a = (gradient / g).cross(t);
    if (a.norm() > kMinSine) return a.normalized();
  }
  if (r > 0.0) {
    const Vec3 a = (ray / r).cross(t);
    if (a.norm() > kMinSine) return a.normalized();
  }
  return anyNormal(t);
}

}  // namespace

void appendStrokeRibbon(const RenderStroke& stroke, const std::vector<Vec3>& gradientsWorld, RibbonMesh& mesh) {
  const std::size_t n = stroke.size();
  if (n == 0) return;
  const auto gradient = [&](std::size_t i) { return i < gradientsWorld.size() ? gradientsWorld[i] : Vec3::Zero().eval(); };
  const auto ray = [&](std::size_t i) { return i < stroke.raysWorld.size() ? stroke.raysWorld[i] : Vec3::Zero().eval(); };
  const auto color = [&](std::size_t i) {
    Vec4 c = stroke.colorAt(i);
    const double pressure = i < stroke.pressure.size() ? std::clamp(stroke.pressure[i], 0.0, 1.0) : 1.0;
    c[3] = std::clamp(c[3] * stroke.opacity * (1.0 + stroke.brush.pressureToOpacity * (pressure - 1.0)), 0.0, 1.0);
    return c;
  };
  const std::uint32_t first = static_cast<std::uint32_t>(mesh.positionsWorld.size());
  if (n == 1) {
    // A dab: a square facing the gradient (else the painting ray), as wide as the stroke.
    const Vec3 g = gradient(0), r = ray(0);
    const Vec3 normal = g.norm() > 0.0 ? g.normalized() : r.norm() > 0.0 ? (-r).normalized() : Vec3::UnitZ().eval();
    const Vec3 u = anyNormal(normal), v = normal.cross(u);
    const double h = 0.5 * stroke.widthWorld[0];
    for (const auto& [a, b] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
      mesh.positionsWorld.push_back(stroke.pointsWorld[0] + h * (a * u + b * v));
      mesh.normalsWorld.push_back(normal);
      mesh.colors.push_back(color(0));
    }
    mesh.triangles.push_back({first, first + 1, first + 2});
    mesh.triangles.push_back({first, first + 2, first + 3});
    return;
  }
  Vec3 lastTangent = Vec3::UnitX();
  for (std::size_t i = 0; i < n; ++i) {
    // Central differences inside, one-sided at the ends; a repeated point keeps the last tangent.
    const Vec3 d = stroke.pointsWorld[std::min(i + 1, n - 1)] - stroke.pointsWorld[i > 0 ? i - 1 : 0];
    const Vec3 t = d.norm() > 0.0 ? d.normalized() : lastTangent;
    lastTangent = t;
    const Vec3 across = acrossAt(t, gradient(i), ray(i));
    const Vec3 normal = t.cross(across).normalized();  // the gradient's part normal to t, when across came from it
    const double h = 0.5 * stroke.widthWorld[i];
    mesh.positionsWorld.push_back(stroke.pointsWorld[i] + h * across);
    mesh.positionsWorld.push_back(stroke.pointsWorld[i] - h * across);
    for (int k = 0; k < 2; ++k) {
      mesh.normalsWorld.push_back(normal);
      mesh.colors.push_back(color(i));
    }
  }
  for (std::uint32_t i = 0; i + 1 < n; ++i) {
    const std::uint32_t l0 = first + 2 * i, r0 = l0 + 1, l1 = l0 + 2, r1 = l0 + 3;
    // across = g x t is the left of the stroke seen from outside: left, right, next left.
    mesh.triangles.push_back({l0, r0, l1});
    mesh.triangles.push_back({r0, r1, l1});
  }
}

}  // namespace overcoat
