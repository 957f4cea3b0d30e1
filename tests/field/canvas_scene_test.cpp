#include <catch2/catch.hpp>

#include "field/canvas_scene.h"
#include "test_meshes.h"
#include "util/error.h"

using namespace overcoat;

TEST_CASE("a scene holds several proxies, each with its own field", "[field]") {
  CanvasScene scene;
  Mat4 shifted = Mat4::Identity();
  shifted(0, 3) = 4.0;
  scene.addProxy("ball", test::dataPath("meshes/sphere.obj"));
  scene.addProxy("cube", test::dataPath("meshes/box.obj"), shifted);
  REQUIRE(scene.proxies().size() == 2);
  const Proxy* ball = scene.find("ball");
  const Proxy* cube = scene.find("cube");
  REQUIRE(ball);
  REQUIRE(cube);
  CHECK(scene.find("nothing") == nullptr);
  // Each field is its own proxy's distance only.
  CHECK(ball->field->sample({4, 0, 0}).value == Approx(3.0).epsilon(1e-3));
  CHECK(cube->field->sample({4, 0, 0}).value == Approx(-1.0));
  CHECK(cube->field->sample({0, 0, 0}).value == Approx(3.0));
  CHECK_THROWS_AS(scene.addProxy("ball", test::dataPath("meshes/box.obj")), ArgumentError);
}

TEST_CASE("an inward proxy is flipped on load so its field is negative inside", "[field]") {
  CanvasScene scene;
  const Proxy& p = scene.addProxy("in", test::dataPath("meshes/sphere_inward.obj"));
  CHECK(p.report.flipped);
  CHECK(p.field->sample({0, 0, 0}).value < -0.9);
}
