#pragma once
// The viewport's orbiting camera: it turns about a centre at a distance, with world up +Y
// (the convention of render/orbit_camera.h: azimuth 0 looks from +Z, positive azimuth moves
// the eye towards +X, elevation above the XZ plane). Orbit, pan and zoom take window-pixel
// drags, so a drag of the same length feels the same at any window size.

#include "geometry/camera.h"
#include "geometry/aabb.h"

namespace overcoat::app {

class ViewportCamera {
 public:
  // Adopts the eye, target, projection and field of view of `camera` (a named camera).
  void setFrom(const Camera& camera);
  // Frames `boundsWorld` (its bounding sphere fills the view), keeping the angles.
  void frame(const Aabb& boundsWorld);

  // Drag deltas in window pixels (x right, y down).
  void orbit(double dxPixels, double dyPixels);
  void pan(double dxPixels, double dyPixels, int viewHeightPixels);
  // Positive steps move closer (wheel away from the user); a drag zooms with dy.
  void zoom(double steps);

  // The camera rendering widthPixels x heightPixels (the window's framebuffer).
  Camera camera(int widthPixels, int heightPixels) const;

  Vec3 center() const { return center_; }
  double distance() const { return distance_; }
  double azimuthDeg() const { return azimuthDeg_; }
  double elevationDeg() const { return elevationDeg_; }

 private:
  Vec3 center_ = Vec3::Zero();    // world units
  double distance_ = 5.0;         // world units, eye to centre
  double azimuthDeg_ = 0.0;
  double elevationDeg_ = 0.0;     // clamped to (-89.9, 89.9): the view never looks straight down +-Y
  Projection projection_ = Projection::Perspective;
  double fovYDeg_ = 40.0;
  double orthoHeight_ = 2.0;      // world units at distance_; scales with zoom
};

}  // namespace overcoat::app
