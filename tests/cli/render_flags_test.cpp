#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "cli/render_flags.h"
#include "render/turntable.h"
#include "render/render_fixtures.h"
#include "util/error.h"

using namespace overcoat;

TEST_CASE("Flag text forms parse, and bad ones are clear errors", "[render][flags]") {
  CHECK(parseImageSize("1280x720", "--size") == std::pair<int, int>(1280, 720));
  CHECK(parseImageSize("16384X1", "--size") == std::pair<int, int>(16384, 1));
  for (const char* bad : {"0x0", "0x10", "x10", "10x", "10", "10x10x10", "-5x5", "1.5x3", "abcxdef", "16385x100"}) {
    INFO(bad);
    CHECK_THROWS_AS(parseImageSize(bad, "--size"), ArgumentError);
    CHECK_THROWS_WITH(parseImageSize(bad, "--size"), Catch::Contains("--size"));
  }
  CHECK_THROWS_WITH(parseImageSize("20000x20000", "--size"), Catch::Contains("too large"));

  CHECK(parseBackground("0,0.5,1", "--background") == Vec4(0, 0.5, 1, 1));
  CHECK(parseBackground("0,0,0,0", "--background") == Vec4(0, 0, 0, 0));
  CHECK_THROWS_WITH(parseBackground("1,1", "--background"), Catch::Contains("R,G,B"));
  CHECK_THROWS_WITH(parseBackground("2,0,0", "--background"), Catch::Contains("0..1"));
  CHECK_THROWS(parseBackground("nan,0,0", "--background"));

  const OrbitSpec o = parseOrbit("30,-10", "--orbit");
  CHECK(o.azimuthDeg == 30.0);
  CHECK(o.elevationDeg == -10.0);
  CHECK_FALSE(o.distance.has_value());
  CHECK(*parseOrbit("0,0,7.5", "--orbit").distance == 7.5);
  CHECK_THROWS_WITH(parseOrbit("0,95", "--orbit"), Catch::Contains("[-90, 90]"));
  CHECK_THROWS_WITH(parseOrbit("0,0,-1", "--orbit"), Catch::Contains("positive"));
  CHECK_THROWS(parseOrbit("a,b", "--orbit"));

  CHECK(parseFrameRange("0:10", 10, "--range") == std::pair<int, int>(0, 10));
  CHECK(parseFrameRange("3:", 10, "--range") == std::pair<int, int>(3, 10));
  CHECK(parseFrameRange(":4", 10, "--range") == std::pair<int, int>(0, 4));
  CHECK_THROWS_WITH(parseFrameRange("5:5", 10, "--range"), Catch::Contains("less than"));
  CHECK_THROWS_WITH(parseFrameRange("0:11", 10, "--range"), Catch::Contains("10 frames"));
  CHECK_THROWS(parseFrameRange("-1:3", 10, "--range"));
  CHECK_THROWS(parseFrameRange("1-3", 10, "--range"));
}

TEST_CASE("Orbit and turntable cameras circle the painting's centre", "[render][flags]") {
  RenderScene scene;
  Camera base = test::testCamera(Vec3(3, 2, 4), 160, 120);
  scene.cameras = {{"front", base}};
  RenderStroke s;
  s.pointsWorld = {Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  scene.strokes = {s};

  OrbitSpec spec;
  spec.azimuthDeg = 90.0;
  spec.elevationDeg = 0.0;
  spec.distance = 6.0;
  const Camera side = orbitCamera(scene, base, spec);
  CHECK((side.eye - Vec3(6, 0, 0)).norm() < 1e-9);  // azimuth 90: on +X
  CHECK(side.target == Vec3::Zero());
  spec.elevationDeg = 90.0;  // straight down: still a valid camera
  CHECK_NOTHROW(orbitCamera(scene, base, spec).validate("top"));
  spec.distance.reset();
  spec.elevationDeg = 0.0;
  const Camera framed = orbitCamera(scene, base, spec);
  // The bounding sphere (radius sqrt(3)) fits the vertical field of view.
  const double half = std::asin(std::sqrt(3.0) / (framed.eye - framed.target).norm()) * 180.0 / M_PI;
  CHECK(half < 0.5 * base.fovYDeg);

  TurntableSpec turn;
  turn.frames = 8;
  const Camera first = turntableCamera(scene, base, turn, 0);
  // Frame 0 looks from the painting camera's direction.
  CHECK((first.eye - first.target).normalized().dot(base.eye.normalized()) == Approx(1.0));
  const Camera quarter = turntableCamera(scene, base, turn, 2);
  const Eigen::Vector2d a0 = orbitAnglesOf(first, Vec3::Zero()), a2 = orbitAnglesOf(quarter, Vec3::Zero());
  CHECK(std::remainder(a2.x() - a0.x(), 360.0) == Approx(90.0));
  CHECK(a2.y() == Approx(a0.y()));
  CHECK_THROWS(turntableCamera(scene, base, turn, 8));
  CHECK(turntableFrameName(0) == "frame_0000.png");
  CHECK(turntableFrameName(123) == "frame_0123.png");
  CHECK(turntableFrameName(12345) == "frame_12345.png");
}

TEST_CASE("A framed camera fills the image with the strokes, looking the same way", "[render][flags]") {
  RenderScene scene;
  RenderStroke s;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) s.pointsWorld.push_back(Vec3(2.0 + 0.8 * u(rng), 0.3 * u(rng), -1.0 + 1.5 * u(rng)));
  scene.strokes = {s};
  for (const bool ortho : {false, true})
    for (const auto& [w, h] : {std::pair{160, 120}, std::pair{90, 200}}) {
      Camera base = test::testCamera(Vec3(-3, 4, 9), w, h);
      if (ortho) {
        base.projection = Projection::Orthographic;
        base.orthoHeight = 30.0;
      }
      const Camera c = framedCamera(scene, base, 0.8);
      INFO((ortho ? "orthographic " : "perspective ") << w << "x" << h);
      CHECK(c.forward().dot(base.forward()) == Approx(1.0));
      // Brute force: every point projected; the extent, as a share of each side.
      double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
      for (const Vec3& p : s.pointsWorld) {
        const Vec2 px = c.project(p);
        CHECK(c.viewDepth(p) > 0.0);
        lo[0] = std::min(lo[0], px.x()), hi[0] = std::max(hi[0], px.x());
        lo[1] = std::min(lo[1], px.y()), hi[1] = std::max(hi[1], px.y());
      }
      const double shareX = (hi[0] - lo[0]) / w, shareY = (hi[1] - lo[1]) / h;
      CHECK(std::max(shareX, shareY) == Approx(0.8).margin(0.01));  // the tighter side is filled
      CHECK(std::max(shareX, shareY) <= 0.8 + 1e-9);
      // Centred on the binding side, within a pixel.
      if (shareX > shareY) CHECK(0.5 * (lo[0] + hi[0]) == Approx(0.5 * w).margin(1.0));
      else CHECK(0.5 * (lo[1] + hi[1]) == Approx(0.5 * h).margin(1.0));
    }
  CHECK_THROWS_AS(framedCamera(scene, test::testCamera(Vec3(0, 0, 5)), 1.5), ArgumentError);
  CHECK(framedCamera(RenderScene{}, test::testCamera(Vec3(0, 0, 5)), 0.9).eye == Vec3(0, 0, 5));
}

TEST_CASE("The flags render and turntable share are checked before anything is loaded", "[render][flags]") {
  RenderFlagText text;
  text.size = "64x32";
  text.background = "0,0,0,0.5";
  text.depthOffset = "0.25";
  text.showProxies = true;
  text.hideStrokes = true;
  const RenderFlags flags = parseRenderFlags(text);
  REQUIRE(flags.sizePixels);
  CHECK(*flags.sizePixels == std::pair<int, int>{64, 32});
  CHECK(flags.options.background == Vec4(0, 0, 0, 0.5));
  CHECK(*flags.options.depthOffset == 0.25);
  CHECK(flags.options.showProxies);
  CHECK_FALSE(flags.options.showStrokes);
  text.depthOffset = "-1";
  CHECK_THROWS_WITH(parseRenderFlags(text), Catch::Contains("--depth-offset") && Catch::Contains(">= 0"));
  text.depthOffset.clear();
  CHECK_FALSE(parseRenderFlags(text).options.splatOrder);  // the painting's unless given
  text.splatOrder = "view_axis";
  CHECK(*parseRenderFlags(text).options.splatOrder == SplatOrder::ViewAxis);
  text.splatOrder = "depth";
  CHECK_THROWS_WITH(parseRenderFlags(text), Catch::Contains("--splat-order") && Catch::Contains("painting_ray"));
  text.splatOrder.clear();
  text.size = "0x4";
  CHECK_THROWS_WITH(parseRenderFlags(text), Catch::Contains("--size"));
  text.size.clear();
  text.background = "2,0,0";
  CHECK_THROWS_WITH(parseRenderFlags(text), Catch::Contains("--background"));

  RenderScene scene;
  scene.cameras = {{"front", test::testCamera(Vec3(0, 0, 5), 160, 120)}, {"side", test::testCamera(Vec3(5, 0, 0), 80, 60)}};
  RenderFlags chosen;
  CHECK(chooseCamera(scene, chosen).eye == Vec3(0, 0, 5));  // the first by default
  chosen.camera = "side";
  chosen.sizePixels = std::pair<int, int>{40, 30};
  const Camera side = chooseCamera(scene, chosen);
  CHECK(side.eye == Vec3(5, 0, 0));
  CHECK(side.widthPixels == 40);
  CHECK(side.heightPixels == 30);
  chosen.camera = "top";
  CHECK_THROWS_WITH(chooseCamera(scene, chosen), Catch::Contains("no camera named 'top'") && Catch::Contains("front, side"));
}
