// The renderer draws through the embedder's Camera (src/embed/camera.h): the precomputed
// projector used for splats and the GL matrices must agree with it exactly, so a painting
// seen from its painting camera lands where it was painted.

#include <catch2/catch.hpp>
#include <random>

#include "geometry/camera.h"
#include "render/camera_projector.h"

using namespace overcoat;

namespace {

std::vector<Camera> someCameras() {
  Camera a;
  a.eye = Vec3(1.0, 2.0, 6.0);
  a.target = Vec3(0.2, -0.1, 0.0);
  a.up = Vec3(0.1, 1.0, 0.0);
  a.fovYDeg = 35.0;
  a.widthPixels = 640;
  a.heightPixels = 360;
  Camera b = a;
  b.projection = Projection::Orthographic;
  b.orthoHeight = 3.0;
  b.widthPixels = 200;
  b.heightPixels = 300;
  return {a, b};
}

}  // namespace

TEST_CASE("CameraProjector projects, measures depth and scales widths exactly as Camera does", "[render][camera]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Camera& c : someCameras()) {
    const CameraProjector projector(c);
    for (int i = 0; i < 200; ++i) {
      const Vec3 p(u(rng), u(rng), u(rng));
      const Vec2 s = c.project(p);
      const Eigen::Vector3d q = projector.project(p);
      CHECK((q.head<2>() - s).norm() < 1e-9);
      CHECK(q.z() == Approx(c.viewDepth(p)));
      CHECK(projector.pixelsPerWorld(q.z()) == Approx(c.pixelsPerWorld(q.z())));
      // Camera's own additions for the renderer: pixelsPerWorld is 1 / worldPerPixel, and
      // unproject inverts project + viewDepth along rayThrough.
      CHECK(1.0 / c.pixelsPerWorld(c.viewDepth(p)) == Approx(c.worldPerPixel(p)));
      CHECK((c.unproject(s, c.viewDepth(p)) - p).norm() < 1e-9);
      CHECK((c.rayThrough(s).direction.cross((p - c.rayThrough(s).origin).normalized())).norm() < 1e-9);
    }
  }
}

TEST_CASE("Camera::clipFromWorld maps points to the pixels project() gives", "[render][camera]") {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Camera& c : someCameras()) {
    const Eigen::Matrix4d m = c.clipFromWorld(1.0, 20.0);
    for (int i = 0; i < 100; ++i) {
      const Vec3 p(u(rng), u(rng), u(rng));
      const Eigen::Vector4d clip = m * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
      const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
      const Vec2 s(0.5 * (ndc.x() + 1.0) * c.widthPixels, 0.5 * (1.0 - ndc.y()) * c.heightPixels);
      CHECK((s - c.project(p)).norm() < 1e-6);
      CHECK(std::abs(ndc.z()) < 1.0);  // within [near, far]
    }
  }
}

TEST_CASE("Camera::withSize keeps the view and the vertical field of view", "[render][camera]") {
  const Camera c = someCameras()[0];
  const Camera wide = c.withSize(1280, 360);
  CHECK(wide.widthPixels == 1280);
  CHECK(wide.heightPixels == 360);
  CHECK(wide.eye == c.eye);
  CHECK(wide.fovYDeg == c.fovYDeg);
  // The same point is as many pixels from the vertical centre line as before.
  const Vec3 p(0.3, 0.4, 0.1);
  CHECK(wide.project(p).y() == Approx(c.project(p).y()));
}
