#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/camera.h"
#include "embed_fixtures.h"
#include "util/error.h"

using namespace overcoat;

TEST_CASE("camera rays project back onto their image point", "[embed][camera]") {
  for (const Camera& camera : {test::frontCamera(), test::orthoCamera(), [] {
         Camera c = test::frontCamera();
         c.eye = Vec3(3.0, 2.0, -4.0);
         c.target = Vec3(0.2, -0.1, 0.3);
         c.up = Vec3(0.1, 1.0, 0.2);
         c.widthPixels = 333;
         c.heightPixels = 777;
         return c;
       }()}) {
    camera.validate("test");
    for (const Vec2& s : {Vec2(0.0, 0.0), Vec2(320.0, 240.0), Vec2(12.5, 401.25), Vec2(-50.0, 900.0)}) {
      const Ray ray = camera.rayThrough(s);
      CHECK(ray.direction.norm() == Approx(1.0));
      for (const double t : {0.5, 3.0, 40.0}) {
        const Vec2 back = camera.project(ray.at(t));
        CHECK(back.x() == Approx(s.x()).margin(1e-9));
        CHECK(back.y() == Approx(s.y()).margin(1e-9));
      }
    }
  }
}

TEST_CASE("camera pixel convention: origin top-left, x right, y down", "[embed][camera]") {
  const Camera c = test::frontCamera();
  // The image centre looks straight ahead.
  CHECK((c.rayThrough(Vec2(320.0, 240.0)).direction - Vec3(0.0, 0.0, -1.0)).norm() < 1e-12);
  // The top-left corner looks left (-x) and up (+y).
  const Vec3 d = c.rayThrough(Vec2(0.0, 0.0)).direction;
  CHECK(d.x() < 0.0);
  CHECK(d.y() > 0.0);
  // The top edge's centre is half the vertical field of view up.
  const Vec3 top = c.rayThrough(Vec2(320.0, 0.0)).direction;
  CHECK(std::atan2(top.y(), -top.z()) == Approx(20.0 * M_PI / 180.0));
  // One pixel at depth 5 along the axis: 2 tan(20 deg) 5 / 480 world units.
  CHECK(c.worldPerPixel(Vec3(0.0, 0.0, 0.0)) == Approx(2.0 * std::tan(20.0 * M_PI / 180.0) * 5.0 / 480.0));
  const Camera o = test::orthoCamera(3.0);
  CHECK(o.worldPerPixel(Vec3(0.3, 0.0, -7.0)) == Approx(3.0 / 480.0));
  // Orthographic rays are parallel, starting on the eye plane.
  const Ray r = o.rayThrough(Vec2(0.0, 480.0));
  CHECK((r.direction - Vec3(0.0, 0.0, -1.0)).norm() < 1e-12);
  CHECK(r.origin.x() == Approx(-1.5 * 640.0 / 480.0));
  CHECK(r.origin.y() == Approx(-1.5));
  CHECK(r.origin.z() == Approx(5.0));
}

TEST_CASE("degenerate cameras are refused", "[embed][camera]") {
  Camera c = test::frontCamera();
  c.target = c.eye;
  CHECK_THROWS_AS(c.validate("cam"), ArgumentError);
  c = test::frontCamera();
  c.up = Vec3(0.0, 0.0, 1.0);
  CHECK_THROWS_AS(c.validate("cam"), ArgumentError);
  c = test::frontCamera();
  c.fovYDeg = 180.0;
  CHECK_THROWS_AS(c.validate("cam"), ArgumentError);
  c = test::orthoCamera();
  c.orthoHeight = 0.0;
  CHECK_THROWS_AS(c.validate("cam"), ArgumentError);
  c = test::frontCamera();
  c.widthPixels = 0;
  CHECK_THROWS_AS(c.validate("cam"), ArgumentError);
}
