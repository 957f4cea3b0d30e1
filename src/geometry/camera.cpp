#include "geometry/camera.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "util/error.h"

namespace overcoat {

bool sameView(const Camera& a, const Camera& b) {
  return a.eye == b.eye && a.target == b.target && a.up == b.up && a.projection == b.projection &&
         a.fovYDeg == b.fovYDeg && a.orthoHeight == b.orthoHeight && a.widthPixels == b.widthPixels &&
         a.heightPixels == b.heightPixels;
}

const char* projectionName(Projection projection) {
  return projection == Projection::Perspective ? "perspective" : "orthographic";
}

void Camera::validate(const std::string& where) const {
  const auto finite = [](const Vec3& v) { return v.allFinite(); };
  if (!finite(eye) || !finite(target) || !finite(up)) throw ArgumentError(where, "eye, target and up must be finite");
  const Vec3 view = target - eye;
  if (!(view.norm() > 0.0)) throw ArgumentError(where, "eye and target are the same point");
  if (!(up.norm() > 0.0)) throw ArgumentError(where, "up is the zero vector");
  // Parallel up and view leave the image's x axis undefined.
  if (view.normalized().cross(up.normalized()).norm() < 1e-9) throw ArgumentError(where, "up is parallel to the view direction");
  if (widthPixels < 1 || heightPixels < 1) throw ArgumentError(where, "width and height must be at least 1 pixel");
  if (projection == Projection::Perspective) {
    if (!std::isfinite(fovYDeg) || fovYDeg <= 0.0 || fovYDeg >= 180.0) {
      std::ostringstream os;
      os << "fov_y_deg must be in (0, 180), got " << fovYDeg;
      throw ArgumentError(where, os.str());
    }
  } else if (!std::isfinite(orthoHeight) || orthoHeight <= 0.0) {
    std::ostringstream os;
    os << "ortho_height must be a positive number of world units, got " << orthoHeight;
    throw ArgumentError(where, os.str());
  }
}

Vec3 Camera::forward() const { return (target - eye).normalized(); }
Vec3 Camera::right() const { return forward().cross(up).normalized(); }
Vec3 Camera::imageUp() const { return right().cross(forward()); }

Ray Camera::rayThrough(const Vec2& s) const {
  const Vec3 f = forward(), r = right(), u = imageUp();
  // Normalised device coordinates: x in [-1, 1] left to right, y in [-1, 1] bottom to top.
  const double xNdc = 2.0 * s.x() / widthPixels - 1.0;
  const double yNdc = 1.0 - 2.0 * s.y() / heightPixels;
  Ray ray;
  if (projection == Projection::Perspective) {
    const double h = std::tan(0.5 * fovYDeg * std::numbers::pi / 180.0);
    ray.origin = eye;
    ray.direction = (f + xNdc * h * aspect() * r + yNdc * h * u).normalized();
  } else {
    const double halfH = 0.5 * orthoHeight;
    ray.origin = eye + xNdc * halfH * aspect() * r + yNdc * halfH * u;
    ray.direction = f;
  }
  return ray;
}

Vec2 Camera::project(const Vec3& p) const {
  const Vec3 f = forward(), r = right(), u = imageUp();
  const Vec3 v = p - eye;
  double xNdc, yNdc;
  if (projection == Projection::Perspective) {
    const double h = std::tan(0.5 * fovYDeg * std::numbers::pi / 180.0);
    const double z = v.dot(f);
    if (!(z > 0.0)) return Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
    xNdc = v.dot(r) / (z * h * aspect());
    yNdc = v.dot(u) / (z * h);
  } else {
    const double halfH = 0.5 * orthoHeight;
    xNdc = v.dot(r) / (halfH * aspect());
    yNdc = v.dot(u) / halfH;
  }
  return {0.5 * (xNdc + 1.0) * widthPixels, 0.5 * (1.0 - yNdc) * heightPixels};
}

double Camera::worldPerPixel(const Vec3& p) const {
  if (projection == Projection::Orthographic) return orthoHeight / heightPixels;
  const double h = std::tan(0.5 * fovYDeg * std::numbers::pi / 180.0);
  return 2.0 * h * std::max(viewDepth(p), 0.0) / heightPixels;
}

double Camera::pixelsPerWorld(double depthView) const {
  if (projection == Projection::Orthographic) return heightPixels / orthoHeight;
  const double h = std::tan(0.5 * fovYDeg * std::numbers::pi / 180.0);
  return heightPixels / (2.0 * h * depthView);
}

Vec3 Camera::unproject(const Vec2& s, double depthView) const {
  const Ray ray = rayThrough(s);
  return ray.origin + ((depthView - viewDepth(ray.origin)) / ray.direction.dot(forward())) * ray.direction;
}

Eigen::Matrix4d Camera::clipFromWorld(double n, double fa) const {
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
  if (projection == Projection::Perspective) {
    const double h = std::tan(0.5 * fovYDeg * std::numbers::pi / 180.0);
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

Camera Camera::withSize(int w, int h) const {
  Camera c = *this;
  c.widthPixels = w;
  c.heightPixels = h;
  return c;
}

}  // namespace overcoat
