// Pressure modulates width and opacity as a brush setting (issue 6): the painting's brush
// keys pressure_to_width / pressure_to_opacity reach the renderer through
// renderSceneFromPainting, on strokes stored as the embedder stores them.

#include <catch2/catch.hpp>

#include "render/painting_renderer.h"
#include "render_fixtures.h"

using namespace overcoat;
using test::imageLine;
using test::paintStroke;
using test::pixel;
using test::sphereHit;
using test::testCamera;

namespace {

// Pressure along the stroke: 0.2 at x = 20 px, rising linearly to 1 at x = 140 px.
double rampPressure(double xPixels) { return 0.2 + 0.8 * (xPixels - 20.0) / 120.0; }

// A black stroke across the sphere at y = 60 with the pressure ramp, stored as the embedder
// stores it (width = width_px * pressure * world size of a pixel), rendered through a painting
// whose brush has these settings.
RgbaImage renderRamp(GlContext& context, double pressureToWidth, double pressureToOpacity) {
  const Camera camera = testCamera(Vec3(0, 0, 5), 160, 120);
  const std::vector<Eigen::Vector2d> px = imageLine({20, 60}, {140, 60}, 25);
  RenderStroke s = paintStroke(camera, px, 16.0, Vec4(0, 0, 0, 1), 1, sphereHit(Vec3::Zero(), 2.0));
  REQUIRE(s.size() == px.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.pressure[i] = rampPressure(px[i].x());
    s.widthWorld[i] *= s.pressure[i];
  }
  Painting painting = test::testPainting({{"front", camera}}, {s});
  painting.strokes[0].brush.pressureToWidth = pressureToWidth;
  painting.strokes[0].brush.pressureToOpacity = pressureToOpacity;
  const RenderScene scene = renderSceneFromPainting(painting, "ramp.json");
  PaintingRenderer renderer(context, scene);
  RenderOptions options;
  options.depthOffset = 0.0;
  return renderer.render(camera, options);
}

// Coverage of a black stroke on white summed down column x, pixels.
double strokeThicknessAt(const RgbaImage& image, int x) {
  double n = 0.0;
  for (int y = 0; y < image.height; ++y) n += (255.0 - pixel(image, x, y)[0]) / 255.0;
  return n;
}

// Darkness 0..1 of the stroke's centre at column x.
double darknessAt(const RgbaImage& image, int x) { return (255.0 - pixel(image, x, 60)[0]) / 255.0; }

}  // namespace

TEST_CASE("pressure_to_width 1 narrows the stroke where pressure is low, 0 keeps it uniform", "[render][gl]") {
  auto context = test::testContext();
  // Columns 35 and 125 lie symmetrically about the sphere's centre, at equal depth.
  const double lowP = rampPressure(35), highP = rampPressure(125);
  const RgbaImage proportional = renderRamp(*context, 1.0, 0.0);
  const double thinP = strokeThicknessAt(proportional, 35), thickP = strokeThicknessAt(proportional, 125);
  INFO("proportional: " << thinP << " px at pressure " << lowP << ", " << thickP << " px at " << highP);
  CHECK(thickP > 12.0);
  CHECK(thinP / thickP == Approx(lowP / highP).margin(0.08));

  const RgbaImage uniform = renderRamp(*context, 0.0, 0.0);
  const double thinU = strokeThicknessAt(uniform, 35), thickU = strokeThicknessAt(uniform, 125);
  INFO("uniform: " << thinU << " px and " << thickU << " px");
  CHECK(thinU == Approx(thickU).epsilon(0.08));
  CHECK(thickU == Approx(16.0).margin(2.0));  // width_px at full pressure everywhere

  // Half way: width scale 1 + 0.5 (pressure - 1).
  const RgbaImage half = renderRamp(*context, 0.5, 0.0);
  CHECK(strokeThicknessAt(half, 35) / strokeThicknessAt(half, 125) ==
        Approx((1.0 + 0.5 * (lowP - 1.0)) / (1.0 + 0.5 * (highP - 1.0))).margin(0.08));
}

TEST_CASE("pressure_to_opacity 1 fades the stroke where pressure is low, 0 keeps it opaque", "[render][gl]") {
  auto context = test::testContext();
  const double lowP = rampPressure(35), highP = rampPressure(125);
  const RgbaImage faded = renderRamp(*context, 0.0, 1.0);
  INFO("darkness " << darknessAt(faded, 35) << " at pressure " << lowP << ", " << darknessAt(faded, 125) << " at " << highP);
  CHECK(darknessAt(faded, 35) == Approx(lowP).margin(0.06));
  CHECK(darknessAt(faded, 125) == Approx(highP).margin(0.06));

  const RgbaImage opaque = renderRamp(*context, 0.0, 0.0);
  CHECK(darknessAt(opaque, 35) > 0.97);
  CHECK(darknessAt(opaque, 125) > 0.97);
}

TEST_CASE("The default brush renders a painting's stored widths unchanged", "[render]") {
  // Brush defaults (width proportional to pressure, as stored; opacity unaffected) keep
  // paintings from before these settings rendering as they did.
  const Camera camera = testCamera(Vec3(0, 0, 5), 160, 120);
  RenderStroke s = paintStroke(camera, imageLine({20, 60}, {140, 60}, 9), 10.0, Vec4(0, 0, 0, 1), 1,
                               sphereHit(Vec3::Zero(), 2.0));
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.pressure[i] = 0.1 * static_cast<double>(i);  // 0 included
    s.widthWorld[i] *= s.pressure[i];
  }
  const Painting painting = test::testPainting({{"front", camera}}, {s});
  REQUIRE(painting.strokes[0].brush.pressureToWidth == 1.0);
  REQUIRE(painting.strokes[0].brush.pressureToOpacity == 0.0);
  const RenderScene scene = renderSceneFromPainting(painting, "p.json");
  REQUIRE(scene.strokes.size() == 1);
  CHECK(scene.strokes[0].widthWorld == s.widthWorld);
  CHECK(scene.strokes[0].brush.pressureToWidth == 0.0);  // already in the stored widths
  CHECK(scene.strokes[0].brush.pressureToOpacity == 0.0);

  // pressure_to_width 0 at a point of pressure 0: the full width, from the stroke's camera.
  Painting flat = painting;
  flat.strokes[0].brush.widthPixels = 10.0;  // as painted (testPainting leaves the default)
  flat.strokes[0].brush.pressureToWidth = 0.0;
  const RenderScene flatScene = renderSceneFromPainting(flat, "p.json");
  CHECK(flatScene.strokes[0].widthWorld[0] ==
        Approx(10.0 * camera.worldPerPixel(s.pointsWorld[0])).epsilon(1e-9));
  CHECK(flatScene.strokes[0].widthWorld[5] == Approx(s.widthWorld[5] / 0.5).epsilon(1e-9));
}
