#pragma once
// The camera a stroke was painted in: maps a 2D point on the image to a view ray and back.
//
// Image coordinates (sPixels): continuous, origin at the top-left corner of the image, x to
// the right, y down, in pixels. Pixel (i, j) covers [i, i+1) x [j, j+1); its centre is
// (i + 0.5, j + 0.5). A stroke point (x, y) is used as given: the ray passes through that
// continuous image position, so (0, 0) is the top-left corner, not a pixel centre.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "geometry/ray.h"
#include "geometry/vec2.h"

namespace overcoat {

enum class Projection { Perspective, Orthographic };

// "perspective" / "orthographic".
const char* projectionName(Projection projection);

struct Camera {
  Vec3 eye = Vec3(0.0, 0.0, 5.0);   // world units
  Vec3 target = Vec3::Zero();       // world units; the view looks from eye to target
  Vec3 up = Vec3::UnitY();          // need not be orthogonal to the view direction
  Projection projection = Projection::Perspective;
  double fovYDeg = 40.0;            // perspective: full vertical field of view, degrees
  double orthoHeight = 2.0;         // orthographic: height of the view volume, world units
  int widthPixels = 1280;
  int heightPixels = 720;

  // Throws ArgumentError (naming `where`) for a degenerate camera: eye == target, up
  // parallel to the view, non-finite values, fov outside (0, 180), sizes < 1.
  void validate(const std::string& where) const;

  // Orthonormal view basis: forward (eye to target), right, and up as seen on the image.
  Vec3 forward() const;
  Vec3 right() const;
  Vec3 imageUp() const;

  // The view ray through image point sPixels. Perspective rays start at the eye;
  // orthographic rays start on the plane through the eye, all along forward().
  Ray rayThrough(const Vec2& sPixels) const;

  // Image position (pixels) of pWorld; the inverse of rayThrough for any depth in front
  // of the camera. For a perspective camera a point behind the eye gives non-finite values.
  Vec2 project(const Vec3& pWorld) const;

  // Depth of pWorld along forward() from the eye (world units): the view-space z.
  double viewDepth(const Vec3& pWorld) const { return (pWorld - eye).dot(forward()); }

  // World size of one pixel (world units per pixel) at pWorld: how a width given in pixels
  // at paint time becomes a width in the world.
  double worldPerPixel(const Vec3& pWorld) const;

  // Pixels per world unit at view depth depthView (world units, > 0 for perspective): how a
  // width stored in world units becomes a width on this image; 1 / worldPerPixel.
  double pixelsPerWorld(double depthView) const;

  // The point at view depth depthView (world units) on the ray through sPixels: the
  // inverse of project() and viewDepth().
  Vec3 unproject(const Vec2& sPixels, double depthView) const;

  // The OpenGL clip-from-world matrix (column vectors) of this camera with the depth range
  // [nearDepth, farDepth] (world units along forward(); perspective needs 0 < near < far).
  // Maps pWorld to the image position project() gives; view space looks down -z.
  Eigen::Matrix4d clipFromWorld(double nearDepth, double farDepth) const;

  // The same camera rendering widthPixels x heightPixels (the vertical field of view kept).
  Camera withSize(int widthPixels, int heightPixels) const;

  // Image width over height.
  double aspect() const { return static_cast<double>(widthPixels) / static_cast<double>(heightPixels); }
};

// Whether a and b are the same view: the same pose, projection, field of view and image size.
bool sameView(const Camera& a, const Camera& b);

}  // namespace overcoat
