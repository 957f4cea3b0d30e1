#include <catch2/catch.hpp>
#include <random>

#include "embed/camera.h"
#include "render/render_camera.h"

using namespace overcoat;

namespace {

// The embedder's camera with the same settings: a painting must land where it was painted.
Camera embedCamera(const RenderCamera& c) {
  Camera e;
  e.eye = c.eye;
  e.target = c.target;
  e.up = c.up;
  e.projection = c.projection == RenderProjection::Perspective ? Projection::Perspective : Projection::Orthographic;
  e.fovYDeg = c.fovYDeg;
  e.orthoHeight = c.orthoHeight;
  e.widthPixels = c.widthPixels;
  e.heightPixels = c.heightPixels;
  return e;
}

std::vector<RenderCamera> someCameras() {
  RenderCamera a;
  a.eye = Vec3(1.0, 2.0, 6.0);
  a.target = Vec3(0.2, -0.1, 0.0);
  a.up = Vec3(0.1, 1.0, 0.0);
  a.fovYDeg = 35.0;
  a.widthPixels = 640;
  a.heightPixels = 360;
  RenderCamera b = a;
  b.projection = RenderProjection::Orthographic;
  b.orthoHeight = 3.0;
  b.widthPixels = 200;
  b.heightPixels = 300;
  return {a, b};
}

}  // namespace

TEST_CASE("RenderCamera projects exactly as the embedding camera does", "[render][camera]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const RenderCamera& c : someCameras()) {
    const Camera e = embedCamera(c);
    for (int i = 0; i < 200; ++i) {
      const Vec3 p(u(rng), u(rng), u(rng));
      const Eigen::Vector2d s = c.project(p);
      CHECK((s - e.project(p)).norm() < 1e-9);
      CHECK(c.viewDepth(p) == Approx(e.viewDepth(p)));
      CHECK(1.0 / c.pixelsPerWorld(c.viewDepth(p)) == Approx(e.worldPerPixel(p)));
      // unproject inverts project + viewDepth; the ray agrees with the embedder's.
      CHECK((c.unproject(s, c.viewDepth(p)) - p).norm() < 1e-9);
      CHECK((c.rayDirection(s) - e.rayThrough(s).direction).norm() < 1e-9);
      // The precomputed projector used for splats gives the same numbers.
      const CameraProjector projector(c);
      const Eigen::Vector3d q = projector.project(p);
      CHECK((q.head<2>() - s).norm() < 1e-9);
      CHECK(q.z() == Approx(c.viewDepth(p)));
      CHECK(projector.pixelsPerWorld(q.z()) == Approx(c.pixelsPerWorld(q.z())));
    }
  }
}

TEST_CASE("clipFromWorld maps points to the pixels project() gives", "[render][camera]") {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const RenderCamera& c : someCameras()) {
    const Eigen::Matrix4d m = c.clipFromWorld(1.0, 20.0);
    for (int i = 0; i < 100; ++i) {
      const Vec3 p(u(rng), u(rng), u(rng));
      const Eigen::Vector4d clip = m * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
      const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
      const Eigen::Vector2d s(0.5 * (ndc.x() + 1.0) * c.widthPixels, 0.5 * (1.0 - ndc.y()) * c.heightPixels);
      CHECK((s - c.project(p)).norm() < 1e-6);
      CHECK(std::abs(ndc.z()) < 1.0);  // within [near, far]
    }
  }
}

TEST_CASE("RenderCamera::validate rejects degenerate cameras", "[render][camera]") {
  RenderCamera c;
  c.target = c.eye;
  CHECK_THROWS_WITH(c.validate("cam"), Catch::Contains("same point"));
  c = RenderCamera{};
  c.up = Vec3(0, 0, 1);
  CHECK_THROWS_WITH(c.validate("cam"), Catch::Contains("parallel"));
  c = RenderCamera{};
  c.fovYDeg = 180.0;
  CHECK_THROWS_WITH(c.validate("cam"), Catch::Contains("fov_y_deg"));
  c = RenderCamera{};
  c.widthPixels = 0;
  CHECK_THROWS_WITH(c.validate("cam"), Catch::Contains("at least 1 pixel"));
}
