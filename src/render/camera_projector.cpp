#include "render/camera_projector.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace overcoat {

CameraProjector::CameraProjector(const Camera& c)
    : eye_(c.eye),
      forward_(c.forward()),
      right_(c.right()),
      up_(c.imageUp()),
      perspective_(c.projection == Projection::Perspective),
      halfWidth_(0.5 * c.widthPixels),
      halfHeight_(0.5 * c.heightPixels) {
  const double h = perspective_ ? std::tan(0.5 * c.fovYDeg * std::numbers::pi / 180.0) : 0.5 * c.orthoHeight;
  xScale_ = 1.0 / (h * c.aspect());
  yScale_ = 1.0 / h;
  pixelsPerWorldAtUnitDepth_ = perspective_ ? c.heightPixels / (2.0 * h) : c.heightPixels / c.orthoHeight;
}

Eigen::Vector3d CameraProjector::project(const Vec3& p) const {
  const Vec3 v = p - eye_;
  const double z = v.dot(forward_);
  double xNdc = v.dot(right_) * xScale_, yNdc = v.dot(up_) * yScale_;
  if (perspective_) {
    if (!(z > 0.0)) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(), z};
    xNdc /= z;
    yNdc /= z;
  }
  return {(xNdc + 1.0) * halfWidth_, (1.0 - yNdc) * halfHeight_, z};
}

}  // namespace overcoat
