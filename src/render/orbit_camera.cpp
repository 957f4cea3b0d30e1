#include "render/orbit_camera.h"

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
