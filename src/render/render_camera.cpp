#include "render/render_camera.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "util/error.h"

namespace overcoat {

const char* renderProjectionName(RenderProjection projection) {
  return projection == RenderProjection::Perspective ? "perspective" : "orthographic";
}

void RenderCamera::validate(const std::string& where) const {
  if (!eye.allFinite() || !target.allFinite() || !up.allFinite())
    throw ArgumentError(where, "eye, target and up must be finite");
  const Vec3 view = target - eye;
  if (!(view.norm() > 0.0)) throw ArgumentError(where, "eye and target are the same point");
  if (!(up.norm() > 0.0)) throw ArgumentError(where, "up is the zero vector");
  // Parallel up and view leave the image's x axis undefined.
  if (view.normalized().cross(up.normalized()).norm() < 1e-9)
    throw ArgumentError(where, "up is parallel to the view direction");
  if (widthPixels < 1 || heightPixels < 1) throw ArgumentError(where, "width and height must be at least 1 pixel");
  std::ostringstream os;
  if (projection == RenderProjection::Perspective) {
    if (!std::isfinite(fovYDeg) || fovYDeg <= 0.0 || fovYDeg >= 180.0) {
      os << "fov_y_deg must be in (0, 180), got " << fovYDeg;
      throw ArgumentError(where, os.str());
    }
  } else if (!std::isfinite(orthoHeight) || orthoHeight <= 0.0) {
    os << "ortho_height must be a positive number of world units, got " << orthoHeight;
    throw ArgumentError(where, os.str());
  }
}

Vec3 RenderCamera::forward() const { return (target - eye).normalized(); }
Vec3 RenderCamera::right() const { return forward().cross(up).normalized(); }
Vec3 RenderCamera::imageUp() const { return right().cross(forward()); }

namespace {
double tanHalfFov(double fovYDeg) { return std::tan(0.5 * fovYDeg * std::numbers::pi / 180.0); }
}  // namespace

Eigen::Vector2d RenderCamera::project(const Vec3& p) const {
  const Vec3 f = forward(), r = right(), u = imageUp();
  const Vec3 v = p - eye;
  double xNdc, yNdc;
  if (projection == RenderProjection::Perspective) {
    const double h = tanHalfFov(fovYDeg);
    const double z = v.dot(f);
    if (!(z > 0.0)) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    xNdc = v.dot(r) / (z * h * aspect());
    yNdc = v.dot(u) / (z * h);
  } else {
    const double halfH = 0.5 * orthoHeight;
    xNdc = v.dot(r) / (halfH * aspect());
    yNdc = v.dot(u) / halfH;
  }
  return {0.5 * (xNdc + 1.0) * widthPixels, 0.5 * (1.0 - yNdc) * heightPixels};
}

Vec3 RenderCamera::rayDirection(const Eigen::Vector2d& s) const {
  if (projection == RenderProjection::Orthographic) return forward();
  const double xNdc = 2.0 * s.x() / widthPixels - 1.0, yNdc = 1.0 - 2.0 * s.y() / heightPixels;
  const double h = tanHalfFov(fovYDeg);
  return (forward() + xNdc * h * aspect() * right() + yNdc * h * imageUp()).normalized();
}

Vec3 RenderCamera::rayOrigin(const Eigen::Vector2d& s) const {
  if (projection == RenderProjection::Perspective) return eye;
  const double xNdc = 2.0 * s.x() / widthPixels - 1.0, yNdc = 1.0 - 2.0 * s.y() / heightPixels;
  const double halfH = 0.5 * orthoHeight;
  return eye + xNdc * halfH * aspect() * right() + yNdc * halfH * imageUp();
}

Vec3 RenderCamera::unproject(const Eigen::Vector2d& s, double depthView) const {
  const Vec3 d = rayDirection(s);
  return rayOrigin(s) + (depthView / d.dot(forward())) * d;
}

double RenderCamera::pixelsPerWorld(double depthView) const {
  if (projection == RenderProjection::Orthographic) return heightPixels / orthoHeight;
  return heightPixels / (2.0 * tanHalfFov(fovYDeg) * depthView);
}

Eigen::Matrix4d RenderCamera::clipFromWorld(double n, double fa) const {
  const Vec3 f = forward(), r = right(), u = imageUp();
  Eigen::Matrix4d viewFromWorld = Eigen::Matrix4d::Identity();
  // View space: x right, y up, looking down -z (OpenGL's convention).
  viewFromWorld.block<1, 3>(0, 0) = r.transpose();
  viewFromWorld.block<1, 3>(1, 0) = u.transpose();
  viewFromWorld.block<1, 3>(2, 0) = -f.transpose();
  viewFromWorld(0, 3) = -r.dot(eye);
  viewFromWorld(1, 3) = -u.dot(eye);
  viewFromWorld(2, 3) = f.dot(eye);
  Eigen::Matrix4d clipFromView = Eigen::Matrix4d::Zero();
  if (projection == RenderProjection::Perspective) {
    const double h = tanHalfFov(fovYDeg);
    clipFromView(0, 0) = 1.0 / (h * aspect());
    clipFromView(1, 1) = 1.0 / h;
    clipFromView(2, 2) = -(fa + n) / (fa - n);
    clipFromView(2, 3) = -2.0 * fa * n / (fa - n);
    clipFromView(3, 2) = -1.0;
  } else {
    const double halfH = 0.5 * orthoHeight;
    clipFromView(0, 0) = 1.0 / (halfH * aspect());
    clipFromView(1, 1) = 1.0 / halfH;
    clipFromView(2, 2) = -2.0 / (fa - n);
    clipFromView(2, 3) = -(fa + n) / (fa - n);
    clipFromView(3, 3) = 1.0;
  }
  return clipFromView * viewFromWorld;
}

CameraProjector::CameraProjector(const RenderCamera& c)
    : eye_(c.eye),
      forward_(c.forward()),
      right_(c.right()),
      up_(c.imageUp()),
      perspective_(c.projection == RenderProjection::Perspective),
      halfWidth_(0.5 * c.widthPixels),
      halfHeight_(0.5 * c.heightPixels) {
  const double h = perspective_ ? tanHalfFov(c.fovYDeg) : 0.5 * c.orthoHeight;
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

RenderCamera RenderCamera::withSize(int w, int h) const {
  RenderCamera c = *this;
  c.widthPixels = w;
  c.heightPixels = h;
  return c;
}

}  // namespace overcoat
