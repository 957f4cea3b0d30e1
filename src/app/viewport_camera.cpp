#include "app/viewport_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace overcoat::app {
namespace {

constexpr double kDegreesPerPixel = 0.4;  // orbit speed: a 450-pixel drag turns half way round
constexpr double kZoomPerStep = 0.85;     // each wheel step moves 15% closer
constexpr double kMaxElevationDeg = 89.9;

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace

void ViewportCamera::setFrom(const Camera& camera) {
  center_ = camera.target;
  const Vec3 offset = camera.eye - camera.target;
  distance_ = std::max(offset.norm(), 1e-6);
  const Vec3 d = offset / distance_;
  elevationDeg_ = std::clamp(std::asin(std::clamp(d.y(), -1.0, 1.0)) * 180.0 / std::numbers::pi, -kMaxElevationDeg, kMaxElevationDeg);
  azimuthDeg_ = std::atan2(d.x(), d.z()) * 180.0 / std::numbers::pi;
  projection_ = camera.projection;
  fovYDeg_ = camera.fovYDeg;
  orthoHeight_ = camera.orthoHeight;
}

void ViewportCamera::frame(const Aabb& boundsWorld) {
  if (boundsWorld.empty()) return;
  center_ = boundsWorld.center();
  const double radius = std::max(0.5 * boundsWorld.diagonal(), 1e-3);
  const double halfFov = radians(0.5 * fovYDeg_);
  const double newDistance = radius / std::sin(halfFov) * 1.1;  // 10% margin
  if (projection_ == Projection::Orthographic) orthoHeight_ = 2.2 * radius;
  distance_ = newDistance;
}

void ViewportCamera::orbit(double dxPixels, double dyPixels) {
  azimuthDeg_ = std::remainder(azimuthDeg_ - dxPixels * kDegreesPerPixel, 360.0);
  elevationDeg_ = std::clamp(elevationDeg_ + dyPixels * kDegreesPerPixel, -kMaxElevationDeg, kMaxElevationDeg);
}

void ViewportCamera::pan(double dxPixels, double dyPixels, int viewHeightPixels) {
  const Camera c = camera(std::max(viewHeightPixels, 1), std::max(viewHeightPixels, 1));
  // World units per pixel at the centre, so the point under the cursor follows it.
  const double perPixel = c.worldPerPixel(center_);
  center_ += (-dxPixels * c.right() + dyPixels * c.imageUp()) * perPixel;
}

void ViewportCamera::zoom(double steps) {
  const double factor = std::pow(kZoomPerStep, steps);
  distance_ = std::clamp(distance_ * factor, 1e-4, 1e6);
  orthoHeight_ = std::clamp(orthoHeight_ * factor, 1e-4, 1e6);
}

Camera ViewportCamera::camera(int widthPixels, int heightPixels) const {
  const double az = radians(azimuthDeg_), el = radians(elevationDeg_);
  Camera c;
  c.target = center_;
  c.eye = center_ + distance_ * Vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  c.up = Vec3::UnitY();
  c.projection = projection_;
  c.fovYDeg = fovYDeg_;
  c.orthoHeight = orthoHeight_;
  c.widthPixels = std::max(widthPixels, 1);
  c.heightPixels = std::max(heightPixels, 1);
  return c;
}

}  // namespace overcoat::app
