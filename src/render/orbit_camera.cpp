#include "render/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "util/error.h"

namespace overcoat {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}  // namespace

Vec3 orbitCenter(const RenderScene& scene, const Camera& base) {
  const Aabb b = scene.contentBounds();
  return b.empty() ? base.target : b.center();
}

Eigen::Vector2d orbitAnglesOf(const Camera& base, const Vec3& center) {
  const Vec3 d = base.eye - center;
  const double horizontal = std::hypot(d.x(), d.z());
  return {std::atan2(d.x(), d.z()) / kDeg, std::atan2(d.y(), horizontal) / kDeg};
}

Camera framedCamera(const RenderScene& scene, const Camera& base, double fill) {
  if (!(fill > 0.0 && fill <= 1.0)) throw ArgumentError("fit", "the fill must be in (0, 1]");
  Aabb bounds;
  for (const RenderStroke& s : scene.strokes)
    for (const Vec3& p : s.pointsWorld) bounds.extend(p);
  if (bounds.empty()) return base;
  const Vec3 f = base.forward(), r = base.right(), u = base.imageUp();
  const bool perspective = base.projection == Projection::Perspective;
  const double ty = std::tan(0.5 * base.fovYDeg * kDeg), tx = ty * base.aspect();
  Camera c = base;
  Vec3 center = bounds.center();
  // Centre on the content's projected extent; with perspective the extent depends on the
  // distance, so fit and centre again (each round halves the off-centre error at least).
  for (int round = 0; round < 6; ++round) {
    double fitDistance = 0.0, maxX = 0.0, maxY = 0.0, nearest = 0.0;
    for (const RenderStroke& s : scene.strokes)
      for (const Vec3& p : s.pointsWorld) {
        const Vec3 q = p - center;
        const double x = std::abs(q.dot(r)), y = std::abs(q.dot(u)), z = q.dot(f);
        fitDistance = std::max({fitDistance, x / (fill * tx) - z, y / (fill * ty) - z});
        maxX = std::max(maxX, x);
        maxY = std::max(maxY, y);
        nearest = std::max(nearest, -z);
      }
    // Orthographic: the eye sits in front of everything (its rays start on the eye plane).
    const double distance = perspective ? std::max(fitDistance, nearest + 1e-6 * bounds.diagonal())
                                        : nearest + 0.1 * bounds.diagonal() + 1e-9;
    if (!perspective) c.orthoHeight = 2.0 * std::max(maxY, maxX / base.aspect()) / fill;
    c.eye = center - distance * f;
    c.target = center;
    // The projected extent's middle, on the image plane at the centre's depth.
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (const RenderStroke& s : scene.strokes)
      for (const Vec3& p : s.pointsWorld) {
        const Vec3 q = p - c.eye;
        const double depth = perspective ? q.dot(f) / distance : 1.0;
        const double a[2] = {q.dot(r) / depth, q.dot(u) / depth};
        for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], a[k]), hi[k] = std::max(hi[k], a[k]);
      }
    const Vec3 shift = 0.5 * (lo[0] + hi[0]) * r + 0.5 * (lo[1] + hi[1]) * u;
    if (shift.norm() < 1e-9 * bounds.diagonal()) break;
    center += shift;
  }
  c.up = u;
  return c;
}

Camera orbitCamera(const RenderScene& scene, const Camera& base, const OrbitSpec& spec) {
  if (!std::isfinite(spec.azimuthDeg) || !std::isfinite(spec.elevationDeg))
    throw ArgumentError("orbit", "azimuth and elevation must be finite");
  if (spec.elevationDeg < -90.0 || spec.elevationDeg > 90.0)
    throw ArgumentError("orbit", "elevation must be in [-90, 90] degrees");
  if (spec.distance && !(*spec.distance > 0.0 && std::isfinite(*spec.distance)))
    throw ArgumentError("orbit", "distance must be a positive number of world units");

  const Vec3 center = orbitCenter(scene, base);
  const Aabb bounds = scene.contentBounds();
  const double radius = bounds.empty() ? std::max((base.target - base.eye).norm() * 0.25, 1e-6)
                                       : std::max(0.5 * bounds.diagonal(), 1e-6);
  Camera c = base;
  double distance;
  if (spec.distance) {
    distance = *spec.distance;
  } else if (base.projection == Projection::Perspective) {
    // The bounding sphere fits the narrower of the two fields of view, with a 10% margin.
    const double halfY = 0.5 * base.fovYDeg * kDeg;
    const double halfX = std::atan(std::tan(halfY) * base.aspect());
    distance = 1.1 * radius / std::sin(std::min(halfX, halfY));
  } else {
    distance = 3.0 * radius;
  }
  if (base.projection == Projection::Orthographic && !spec.distance)
    c.orthoHeight = 2.2 * radius * std::max(1.0, 1.0 / base.aspect());
  const double az = spec.azimuthDeg * kDeg, el = spec.elevationDeg * kDeg;
  const Vec3 dir(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  c.eye = center + distance * dir;
  c.target = center;
  // The direction the eye moves as elevation grows: always orthogonal to the view, so the
  // camera stays defined looking straight down or up.
  c.up = Vec3(-std::sin(el) * std::sin(az), std::cos(el), -std::sin(el) * std::cos(az));
  return c;
}

}  // namespace overcoat
