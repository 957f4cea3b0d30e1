// The level preview (issue 7's level slider): the renderer draws the selected proxy moved
// onto a level set, translucent, and builds its mesh once per proxy and level.

#include <catch2/catch.hpp>

#include "render/painting_renderer.h"
#include "render_fixtures.h"

using namespace overcoat;
using test::pixel;
using test::testCamera;

namespace {

RenderScene sphereScene() {
  ScriptProxy canvas;
  canvas.name = "canvas";
  canvas.file = canvas.path = std::string(OVERCOAT_DATA_DIR) + "/meshes/sphere.obj";
  RenderScene scene;
  scene.proxies = {canvas};
  test::attachTestProxyFields(scene);
  return scene;
}

// Columns of row y that differ from the white background.
int coveredInRow(const RgbaImage& image, int y) {
  int n = 0;
  for (int x = 0; x < image.width; ++x) n += (pixel(image, x, y) - Eigen::Vector4d(255, 255, 255, 255)).cwiseAbs().maxCoeff() > 20;
  return n;
}

}  // namespace

TEST_CASE("The level preview draws the proxy's level set, built once per level", "[render][gl][preview]") {
  auto context = test::testContext();
  const RenderScene scene = sphereScene();
  PaintingRenderer renderer(*context, scene);
  const Camera camera = testCamera(Vec3(0, 0, 5), 200, 200);
  RenderOptions options;  // no proxy preview: only the level preview draws
  const RgbaImage none = renderer.render(camera, options);
  CHECK(coveredInRow(none, 100) == 0);

  options.levelPreview = LevelPreview{"canvas", 0.0};
  const int atZero = coveredInRow(renderer.render(camera, options), 100);
  options.levelPreview = LevelPreview{"canvas", 0.5};
  const int atHalf = coveredInRow(renderer.render(camera, options), 100);
  renderer.render(camera, options);  // the same level again: no new mesh
  CHECK(renderer.levelPreviewBuilds() == 2);
  // The silhouette of a sphere of radius r seen from 5 away spans 2 r / sqrt(25 - r^2)
  // of tan(fov / 2) = tan(20 deg) per half image.
  const auto span = [](double r) { return 200.0 * (r / std::sqrt(25.0 - r * r)) / std::tan(20.0 * M_PI / 180.0); };
  INFO("level 0: " << atZero << " px wide, level 0.5: " << atHalf << " px");
  CHECK(atZero == Approx(span(1.0)).margin(4));
  CHECK(atHalf == Approx(span(1.5)).margin(4));

  // Translucent: the background shows through.
  const RgbaImage half = renderer.render(camera, options);
  const Eigen::Vector4d centre = pixel(half, 100, 100);
  CHECK(centre.head<3>().maxCoeff() > 120);
  CHECK(centre.head<3>().minCoeff() < 235);

  // An unknown or hidden proxy: nothing.
  options.levelPreview = LevelPreview{"nope", 0.5};
  CHECK(coveredInRow(renderer.render(camera, options), 100) == 0);
  RenderScene hiddenScene = sphereScene();
  hiddenScene.proxies[0].visible = false;
  test::attachTestProxyFields(hiddenScene);
  PaintingRenderer hidden(*context, hiddenScene);
  options.levelPreview = LevelPreview{"canvas", 0.5};
  CHECK(coveredInRow(hidden.render(camera, options), 100) == 0);
}
