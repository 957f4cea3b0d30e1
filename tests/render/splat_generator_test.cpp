#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "render/splat_generator.h"
#include "render/splat_sorter.h"
#include "render_fixtures.h"

using namespace overcoat;
using test::atViewDepth;
using test::imageLine;
using test::paintStroke;
using test::testCamera;

namespace {

double alphaOf(const SplatInstance& s) { return s.rgbaPremultiplied[3] / 65535.0; }

}  // namespace

TEST_CASE("Splats are spaced at a fraction of the projected diameter, ends included", "[render][splats]") {
  const Camera camera = testCamera(Vec3(0, 0, 5), 400, 200);
  const RenderStroke s = paintStroke(camera, imageLine({50, 100}, {350, 100}, 7), 10.0, Vec4(1, 0, 0, 1), 1,
                                     atViewDepth(camera, 5.0));
  const SplatList splats = generateSplats({s}, camera, {});
  REQUIRE(splats.size() > 150);
  CHECK(splats.splats.front().xPixels == Approx(50.0).margin(1e-3));
  CHECK(splats.splats.back().xPixels == Approx(350.0).margin(1e-3));
  for (std::size_t i = 1; i < splats.size(); ++i) {
    const double gap = splats.splats[i].xPixels - splats.splats[i - 1].xPixels;
    CHECK(gap > 0.0);
    CHECK(gap <= 0.15 * 10.0 + 1e-3);
    CHECK(splats.splats[i].radiusPixels == Approx(5.0).epsilon(1e-4));  // painted 10 px wide, seen from the painting camera
  }
  // 300 pixels at 1.5 pixel spacing, plus the end cap.
  CHECK(splats.size() == Approx(201).margin(2));
}

TEST_CASE("Width stored in world units scales with perspective in other views", "[render][splats]") {
  const Camera painted = testCamera(Vec3(0, 0, 5), 320, 240);
  const RenderStroke s = paintStroke(painted, imageLine({100, 120}, {220, 120}, 5), 12.0, Vec4(0, 0, 1, 1), 1,
                                     atViewDepth(painted, 5.0));
  for (double distance : {2.5, 5.0, 10.0, 20.0}) {
    const Camera view = testCamera(Vec3(0, 0, distance), 320, 240);
    const SplatList splats = generateSplats({s}, view, {});
    REQUIRE_FALSE(splats.splats.empty());
    // Diameter = 12 px * 5 / distance: the same world width seen from further away.
    const double expected = 0.5 * 12.0 * 5.0 / distance;
    INFO("camera at distance " << distance);
    CHECK(splats.splats[splats.size() / 2].radiusPixels == Approx(std::max(expected, 0.5)).epsilon(1e-3));
  }
}

TEST_CASE("Positions are perspective-correct: each splat is the projection of a point on the 3D segment", "[render][splats]") {
  const Camera camera = testCamera(Vec3(0, 0, 5), 320, 240, 60.0);
  RenderStroke s;
  s.seq = 0;
  s.pointsWorld = {Vec3(-1.0, -0.5, 3.0), Vec3(1.5, 0.5, -6.0)};  // depth 2 to 11
  s.raysWorld = {(s.pointsWorld[0] - camera.eye).normalized(), (s.pointsWorld[1] - camera.eye).normalized()};
  s.widthWorld = {0.05, 0.05};
  s.pressure = {1.0, 1.0};
  SplatGeneratorOptions options;
  options.depthOffset = 0.0;  // keys are then the plain view depth of p
  const SplatList splats = generateSplats({s}, camera, options);
  REQUIRE(splats.size() > 20);
  for (std::size_t i = 0; i < splats.size(); ++i) {
    const Eigen::Vector2d px(splats.splats[i].xPixels, splats.splats[i].yPixels);
    // The 3D segment point at the splat's depth must project onto the splat.
    const double depth = splats.depthKeys[i];
    const double t = (depth - camera.viewDepth(s.pointsWorld[0])) /
                     (camera.viewDepth(s.pointsWorld[1]) - camera.viewDepth(s.pointsWorld[0]));
    const Vec3 p = s.pointsWorld[0] + t * (s.pointsWorld[1] - s.pointsWorld[0]);
    CHECK((camera.project(p) - px).norm() < 0.02);
    // And its width is the world width at that depth.
    CHECK(2.0 * splats.splats[i].radiusPixels == Approx(std::max(0.05 * camera.pixelsPerWorld(depth), 1.0)).epsilon(2e-3));
  }
}

TEST_CASE("Eq. 10: a later stroke sorts nearer from its painting view, farther from behind", "[render][splats]") {
  const Camera front = testCamera(Vec3(0, 0, 5));
  RenderStroke early = paintStroke(front, imageLine({60, 60}, {100, 60}, 3), 8.0, Vec4(1, 0, 0, 1), 1,
                                   atViewDepth(front, 5.0));
  RenderStroke late = early;
  late.seq = 2;
  SplatGeneratorOptions options;
  options.depthOffset = 0.01;
  const SplatList a = generateSplats({early}, front, options), b = generateSplats({late}, front, options);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Along the central ray d . forward = 1: the shift is exactly C * seq.
    CHECK(b.depthKeys[i] < a.depthKeys[i]);
    CHECK(a.depthKeys[i] - b.depthKeys[i] == Approx(0.01).epsilon(0.02));
  }
  Camera behind = testCamera(Vec3(0, 0, -5));
  const SplatList c = generateSplats({early}, behind, options), d = generateSplats({late}, behind, options);
  REQUIRE(c.size() == d.size());
  REQUIRE(c.size() > 0);
  for (std::size_t i = 0; i < c.size(); ++i) CHECK(d.depthKeys[i] > c.depthKeys[i]);
}

TEST_CASE("The view-axis order shifts by C * seq in view depth from every view", "[render][splats]") {
  const Camera front = testCamera(Vec3(0, 0, 5));
  const RenderStroke stroke = paintStroke(front, imageLine({60, 60}, {100, 60}, 3), 8.0, Vec4(1, 0, 0, 1), 7,
                                          atViewDepth(front, 5.0));
  SplatGeneratorOptions plain, shifted;
  shifted.depthOffset = 0.01;
  shifted.order = SplatOrder::ViewAxis;
  // From the front, the side and behind: the painting ray's cosine with the view axis runs
  // from 1 to -1, the view-axis shift stays 7 * 0.01.
  for (const Vec3& eye : {Vec3(0, 0, 5), Vec3(5, 0, 0.5), Vec3(0.3, 0, -5)}) {
    const Camera view = testCamera(eye);
    const SplatList a = generateSplats({stroke}, view, plain), b = generateSplats({stroke}, view, shifted);
    REQUIRE(a.size() == b.size());
    REQUIRE(a.size() > 0);
    INFO("eye " << eye.transpose());
    for (std::size_t i = 0; i < a.size(); ++i) CHECK(a.depthKeys[i] - b.depthKeys[i] == Approx(0.07).epsilon(1e-4));
  }
}

TEST_CASE("Keys from another view: that view's depths on this view's splats", "[render][splats]") {
  const Camera painted = testCamera(Vec3(0, 0, 5));
  const RenderStroke stroke = paintStroke(painted, imageLine({40, 50}, {120, 80}, 6), 8.0, Vec4(0, 1, 0, 1), 3,
                                          atViewDepth(painted, 5.0));
  const Camera view = testCamera(Vec3(1.0, 0.5, 4.8)), other = testCamera(Vec3(-2.0, 1.0, 4.0));
  SplatGeneratorOptions options;
  const SplatList own = generateSplats({stroke}, view, options);
  options.keyCamera = &other;
  const SplatList keyed = generateSplats({stroke}, view, options);
  REQUIRE(own.size() == keyed.size());
  REQUIRE(own.size() > 20);
  for (std::size_t i = 0; i < own.size(); ++i) {
    // The same splat; its key is the other camera's depth of the 3D point behind it.
    CHECK(std::memcmp(&own.splats[i], &keyed.splats[i], sizeof(SplatInstance)) == 0);
    const Ray ray = view.rayThrough(Eigen::Vector2d(own.splats[i].xPixels, own.splats[i].yPixels));
    const Vec3 p = ray.origin + ray.direction * (own.depthKeys[i] / ray.direction.dot(view.forward()));
    CHECK(keyed.depthKeys[i] == Approx(other.viewDepth(p)).epsilon(1e-5));
    CHECK(own.splats[i].strokeIndex == 0);
  }
}

TEST_CASE("In an orthographic view a later stroke behind an earlier one still sorts behind it", "[render][splats]") {
  // Eq. 10 orders by view depth in both projections: a stroke 1 unit further back, painted
  // later, stays behind (a larger key draws first) unless C * seq outweighs the depth.
  Camera ortho = testCamera(Vec3(0, 0, 5));
  ortho.projection = Projection::Orthographic;
  ortho.orthoHeight = 3.0;
  const RenderStroke front = paintStroke(ortho, imageLine({60, 60}, {100, 60}, 3), 8.0, Vec4(1, 0, 0, 1), 1,
                                         atViewDepth(ortho, 4.0));
  const RenderStroke back = paintStroke(ortho, imageLine({60, 60}, {100, 60}, 3), 8.0, Vec4(0, 0, 1, 1), 2,
                                        atViewDepth(ortho, 5.0));
  SplatGeneratorOptions options;
  options.depthOffset = 0.01;
  const SplatList f = generateSplats({front}, ortho, options), b = generateSplats({back}, ortho, options);
  REQUIRE(f.size() == b.size());
  REQUIRE(f.size() > 0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    CHECK(f.depthKeys[i] == Approx(4.0 - 0.01).epsilon(1e-6));
    CHECK(b.depthKeys[i] == Approx(5.0 - 0.02).epsilon(1e-6));
  }
  // Drawn back to front, the blue stroke behind comes first, the red one in front last.
  const SplatList both = generateSplats({front, back}, ortho, options);
  const std::vector<std::uint32_t> order = backToFrontOrder(both.depthKeys);
  CHECK(both.splats[order.front()].rgbaPremultiplied[2] > 0);
  CHECK(both.splats[order.back()].rgbaPremultiplied[0] > 0);
}

TEST_CASE("Opacity is reached on the centre line whatever the spacing, pressure is a brush setting", "[render][splats]") {
  const Camera camera = testCamera(Vec3(0, 0, 5), 200, 100);
  RenderStroke s = paintStroke(camera, imageLine({40, 50}, {160, 50}, 4), 10.0, Vec4(0, 1, 0, 1), 1,
                               atViewDepth(camera, 5.0));
  s.opacity = 0.5;
  for (double spacing : {0.1, 0.15, 0.25}) {
    s.brush.spacing = spacing;
    const SplatList splats = generateSplats({s}, camera, {});
    REQUIRE(splats.size() > 10);
    const double alpha = alphaOf(splats.splats[5]);
    CHECK(alpha == Approx(1.0 - std::pow(0.5, spacing)).margin(2e-5));
    // The splats overlapping one centre point accumulate to the stroke's opacity.
    CHECK(1.0 - std::pow(1.0 - alpha, 1.0 / spacing) == Approx(0.5).margin(1e-3));
  }
  s.brush.spacing = 0.15;
  s.opacity = 1.0;
  s.pressure.assign(s.size(), 0.5);
  s.brush.pressureToWidth = 1.0;
  s.brush.pressureToOpacity = 1.0;
  const SplatList pressed = generateSplats({s}, camera, {});
  CHECK(pressed.splats[5].radiusPixels == Approx(2.5).epsilon(1e-3));
  CHECK(1.0 - std::pow(1.0 - alphaOf(pressed.splats[5]), 1.0 / 0.15) == Approx(0.5).margin(2e-3));
  // Premultiplied: colour channels carry alpha.
  CHECK(pressed.splats[5].rgbaPremultiplied[1] == pressed.splats[5].rgbaPremultiplied[3]);
  CHECK(pressed.splats[5].rgbaPremultiplied[0] == 0);
}

TEST_CASE("Strokes thinner than a pixel are drawn one pixel wide, proportionally fainter", "[render][splats]") {
  const Camera camera = testCamera(Vec3(0, 0, 5), 200, 100);
  const RenderStroke s = paintStroke(camera, imageLine({40, 50}, {160, 50}, 4), 0.25, Vec4(0, 0, 0, 1), 1,
                                     atViewDepth(camera, 5.0));
  const SplatList splats = generateSplats({s}, camera, {});
  REQUIRE(splats.size() > 10);
  CHECK(splats.splats[3].radiusPixels == Approx(0.5));
  CHECK(1.0 - std::pow(1.0 - alphaOf(splats.splats[3]), 1.0 / 0.15) == Approx(0.25).margin(2e-3));
}

TEST_CASE("Parts behind a perspective camera are clipped, off-image strokes are culled", "[render][splats]") {
  const Camera camera = testCamera(Vec3(0, 0, 5), 160, 120);
  RenderStroke s;
  s.pointsWorld = {Vec3(0.0, 0.0, 0.0), Vec3(0.1, 0.0, 4.0), Vec3(0.2, 0.0, 8.0), Vec3(0.3, 0.1, 0.0)};
  s.raysWorld.assign(4, Vec3(0, 0, -1));
  s.widthWorld.assign(4, 0.02);
  s.pressure.assign(4, 1.0);
  const SplatList splats = generateSplats({s}, camera, {});
  REQUIRE(splats.size() > 0);
  for (const SplatInstance& p : splats.splats) {
    CHECK(std::isfinite(p.xPixels));
    CHECK(std::isfinite(p.yPixels));
    CHECK(std::isfinite(p.radiusPixels));
  }
  for (float k : splats.depthKeys) CHECK(k > 0.0f);

  RenderStroke away = s;
  for (Vec3& p : away.pointsWorld) p += Vec3(50.0, 0.0, 0.0);
  CHECK(generateSplats({away}, camera, {}).size() == 0);
  SplatGeneratorOptions all;
  all.cullOffscreen = false;
  CHECK(generateSplats({away}, camera, all).size() > 0);
}

TEST_CASE("Generation is deterministic and in stroke order", "[render][splats]") {
  const Camera camera = testCamera(Vec3(0, 0, 5), 320, 240);
  std::vector<RenderStroke> strokes;
  for (int k = 0; k < 300; ++k) {
    const double y = 10.0 + 0.7 * k;
    strokes.push_back(paintStroke(camera, imageLine({20, y}, {300, y + 5}, 6), 4.0, Vec4(k / 300.0, 0, 0, 1), k,
                                  test::sphereHit(Vec3::Zero(), 1.5)));
  }
  const SplatList a = generateSplats(strokes, camera, {});
  const SplatList b = generateSplats(strokes, camera, {});
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() > 1000);
  CHECK(std::memcmp(a.splats.data(), b.splats.data(), a.size() * sizeof(SplatInstance)) == 0);
  CHECK(a.depthKeys == b.depthKeys);
  for (std::size_t i = 1; i < a.size(); ++i) CHECK(a.splats[i].rgbaPremultiplied[0] >= a.splats[i - 1].rgbaPremultiplied[0]);
}
