#pragma once
// The camera a painting is rendered through. Same conventions as the camera a stroke was
// painted in (src/embed/camera.h), so a painting seen from its painting camera lands on
// its 2D input exactly:
//
// Image coordinates (sPixels): continuous, origin at the top-left corner of the image, x to
// the right, y down, in pixels; pixel (i, j) covers [i, i+1) x [j, j+1). Perspective:
// fovYDeg is the full vertical field of view. Orthographic: orthoHeight is the full height
// of the view volume in world units. The horizontal extent follows from width / height.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "geometry/vec3.h"

namespace overcoat {

enum class RenderProjection { Perspective, Orthographic };

struct RenderCamera {
  std::string name;
  Vec3 eye = Vec3(0.0, 0.0, 5.0);   // world units
  Vec3 target = Vec3::Zero();       // world units; the view looks from eye to target
  Vec3 up = Vec3::UnitY();          // need not be orthogonal to the view direction
  RenderProjection projection = RenderProjection::Perspective;
  double fovYDeg = 40.0;            // perspective: full vertical field of view, degrees
  double orthoHeight = 2.0;         // orthographic: height of the view volume, world units
  int widthPixels = 1280;
  int heightPixels = 720;

  // Throws ArgumentError (naming `where`) for eye == target, up parallel to the view,
  // non-finite values, fov outside (0, 180), orthoHeight <= 0 or a size below 1 pixel.
  void validate(const std::string& where) const;

  // Orthonormal view basis: forward (eye to target), right, and up as seen on the image.
  Vec3 forward() const;
  Vec3 right() const;
  Vec3 imageUp() const;

  // Depth of pWorld along forward() from the eye (world units): the view-space z.
  double viewDepth(const Vec3& pWorld) const { return (pWorld - eye).dot(forward()); }

  // Image position (pixels) of pWorld. For a perspective camera the point must be in front
  // of the eye (viewDepth > 0); behind it the result is not finite.
  Eigen::Vector2d project(const Vec3& pWorld) const;

  // The unit direction of the view ray through image point sPixels (pixels), and its origin
  // (the eye for perspective; on the plane through the eye for orthographic).
  Vec3 rayDirection(const Eigen::Vector2d& sPixels) const;
  Vec3 rayOrigin(const Eigen::Vector2d& sPixels) const;
  // The point at view depth depthView (world units) on the ray through sPixels: the
  // inverse of project() and viewDepth().
  Vec3 unproject(const Eigen::Vector2d& sPixels, double depthView) const;

  // Pixels per world unit at view depth depthView (world units, > 0 for perspective): how a
  // width stored in world units becomes a width on this image.
  double pixelsPerWorld(double depthView) const;

  // The OpenGL clip-from-world matrix of this camera, with the depth range
  // [nearDepth, farDepth] (world units along forward(); perspective needs 0 < near < far).
  // Maps pWorld to the same image position as project().
  Eigen::Matrix4d clipFromWorld(double nearDepth, double farDepth) const;

  // The same camera rendering widthPixels x heightPixels (vertical field of view kept).
  RenderCamera withSize(int widthPixels, int heightPixels) const;

  double aspect() const { return static_cast<double>(widthPixels) / static_cast<double>(heightPixels); }
};

// "perspective" / "orthographic".
const char* renderProjectionName(RenderProjection projection);

// A camera's projection with its view basis and scales computed once, for projecting many
// points (splat generation): the same results as RenderCamera::project, viewDepth and
// pixelsPerWorld without re-deriving the basis per point.
class CameraProjector {
 public:
  explicit CameraProjector(const RenderCamera& camera);
  // (x, y) image position in pixels and view depth (world units) of pWorld. For a
  // perspective camera x and y are not finite unless depth > 0.
  Eigen::Vector3d project(const Vec3& pWorld) const;
  double pixelsPerWorld(double depthView) const { return perspective_ ? pixelsPerWorldAtUnitDepth_ / depthView : pixelsPerWorldAtUnitDepth_; }
  double viewDepth(const Vec3& pWorld) const { return (pWorld - eye_).dot(forward_); }
  const Vec3& forward() const { return forward_; }

 private:
  Vec3 eye_, forward_, right_, up_;
  bool perspective_;
  double xScale_, yScale_;              // NDC per unit of (view x / depth) or of view x
  double halfWidth_, halfHeight_;       // pixels
  double pixelsPerWorldAtUnitDepth_;
};

}  // namespace overcoat
