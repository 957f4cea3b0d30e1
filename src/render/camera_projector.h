#pragma once
// A camera's projection with its view basis and scales computed once, for projecting many
// points (splat generation): the same results as Camera::project, viewDepth and
// pixelsPerWorld (src/embed/camera.h) without re-deriving the basis per point.

#include <Eigen/Core>

#include "geometry/camera.h"

namespace overcoat {

class CameraProjector {
 public:
  explicit CameraProjector(const Camera& camera);
  // (x, y) image position in pixels (origin top-left, y down) and view depth (world units)
  // of pWorld. For a perspective camera x and y are not finite unless depth > 0.
  Eigen::Vector3d project(const Vec3& pWorld) const;
  // Pixels per world unit at view depth depthView (world units).
  double pixelsPerWorld(double depthView) const {
    return perspective_ ? pixelsPerWorldAtUnitDepth_ / depthView : pixelsPerWorldAtUnitDepth_;
  }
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
