// The renderer kept across edits (the app's live view): the caller changes the scene in
// place and calls sceneChanged(); a proxy preview is rebuilt only when its field changed,
// and new strokes draw on the next frame.

#include <catch2/catch.hpp>

#include "paint/document_canvas.h"
#include "render/painting_renderer.h"
#include "render_fixtures.h"

using namespace overcoat;
using test::pixel;
using test::testCamera;

namespace {

ScriptProxy sphereProxy(const std::string& name, double xWorld) {
  ScriptProxy p;
  p.name = name;
  p.file = p.path = std::string(OVERCOAT_DATA_DIR) + "/meshes/sphere.obj";
  p.worldFromMesh(0, 3) = xWorld;
  return p;
}

// A sculpt raising the front of proxy `name` (a sphere of radius 1 centred at x = xWorld).
DocumentAction frontBump(const std::string& name, double xWorld) {
  DocumentAction a;
  a.input.type = ActionType::Sculpt;
  a.input.proxy = name;
  PaintingSculpt s;
  s.proxy = name;
  s.pointsWorld = {Vec3(xWorld - 0.2, 0, 1), Vec3(xWorld, 0, 1), Vec3(xWorld + 0.2, 0, 1)};
  s.radius = 0.4;
  s.amplitude = 0.3;
  a.sculpts = {s};
  return a;
}

const ProxyPreviewInfo& previewOf(const PaintingRenderer& r, const std::string& name) {
  for (const ProxyPreviewInfo& p : r.proxyPreviews())
    if (p.name == name) return p;
  FAIL("no preview of " << name);
  throw;
}

}  // namespace

TEST_CASE("A sculpt rebuilds its own proxy's preview only, and new strokes draw after sceneChanged",
          "[render][gl][preview]") {
  auto context = test::testContext();
  DocumentState state;
  state.proxies = {sphereProxy("left", -1.5), sphereProxy("right", 1.5)};
  DocumentCanvas canvas;
  canvas.sync(state);
  RenderScene scene;
  scene.proxies = state.proxies;
  attachProxyFields(scene, canvas, true);
  REQUIRE(scene.proxyFields.size() == 2);

  PaintingRenderer renderer(*context, scene);
  const Camera camera = testCamera(Vec3(0, 0, 8), 200, 120);
  RenderOptions options;
  options.showProxies = true;
  options.background = Vec4(0, 0, 0, 1);
  const RgbaImage before = renderer.render(camera, options);
  CHECK(renderer.proxyPreviewBuilds() == 2);
  renderer.sceneChanged();  // nothing changed: nothing is built again
  renderer.render(camera, options);
  CHECK(renderer.proxyPreviewBuilds() == 2);
  const std::size_t rightTriangles = previewOf(renderer, "right").previewTriangles;

  // The sculpt changes the left field in place; the right one is the same object.
  state.actions.push_back(frontBump("left", -1.5));
  canvas.sync(state);
  attachProxyFields(scene, canvas, true);
  renderer.sceneChanged();
  renderer.render(camera, options);
  CHECK(renderer.proxyPreviewBuilds() == 3);
  CHECK(previewOf(renderer, "left").sculpts == 1);
  CHECK(previewOf(renderer, "right").sculpts == 0);
  CHECK(previewOf(renderer, "right").previewTriangles == rightTriangles);

  // A stroke added to the scene in place draws on the next frame.
  RenderOptions strokes;
  strokes.background = Vec4(0, 0, 0, 1);
  const RgbaImage empty = renderer.render(camera, strokes);
  CHECK(pixel(empty, 100, 60) == Eigen::Vector4d(0, 0, 0, 255));
  scene.strokes.push_back(test::paintStroke(camera, test::imageLine({60, 60}, {140, 60}, 9), 8.0, Vec4(1, 1, 1, 1), 1,
                                            [](const Vec3&, const Vec3&) -> std::optional<double> { return 8.0; }));
  renderer.sceneChanged();
  const RgbaImage painted = renderer.render(camera, strokes);
  CHECK(pixel(painted, 100, 60)[0] > 200);

  // Removing a proxy drops its preview.
  state.proxies.pop_back();
  scene.proxies = state.proxies;
  canvas.sync(state);
  attachProxyFields(scene, canvas, true);
  renderer.sceneChanged();
  renderer.render(camera, options);
  CHECK(renderer.proxyPreviews().size() == 1);
  CHECK(renderer.proxyPreviewBuilds() == 3);
  // The right proxy's preview is gone from the image; the left one is still drawn. The
  // spheres' centres are 31 pixels either side of the middle (20.6 pixels a unit at 8 away);
  // row 72 is below the white stroke.
  const RgbaImage leftOnly = renderer.render(camera, options);
  CHECK(pixel(before, 131, 72)[2] > 30);
  CHECK(pixel(leftOnly, 131, 72) == Eigen::Vector4d(0, 0, 0, 255));
  CHECK(pixel(leftOnly, 69, 72)[2] > 30);
}

TEST_CASE("Background proxy previews draw the old preview until the new one is built, then the same image",
          "[render][gl][preview]") {
  auto context = test::testContext();
  DocumentState state;
  state.proxies = {sphereProxy("left", -1.5)};
  DocumentCanvas canvas;
  canvas.sync(state);
  RenderScene scene;
  scene.proxies = state.proxies;
  attachProxyFields(scene, canvas, true);
  const Camera camera = testCamera(Vec3(0, 0, 8), 200, 120);
  RenderOptions options;
  options.showProxies = true;
  options.background = Vec4(0, 0, 0, 1);

  PaintingRenderer background(*context, scene);
  background.setBackgroundProxyPreviews(true);
  background.render(camera, options);  // starts the build
  background.waitForProxyPreviews();
  CHECK(background.proxyPreviewReady());
  const RgbaImage unsculpted = background.render(camera, options);
  CHECK_FALSE(background.proxyPreviewsPending());
  CHECK(background.proxyPreviewBuilds() == 1);

  // A sculpt: the live field changes in place while the copy is meshed.
  state.actions.push_back(frontBump("left", -1.5));
  canvas.sync(state);
  attachProxyFields(scene, canvas, true);
  background.sceneChanged();
  // The frame that starts the build cannot have it (it is looked for once, as it starts):
  // the unsculpted preview is drawn, and the build stays pending until a render takes it.
  const RgbaImage meanwhile = background.render(camera, options);
  CHECK(background.proxyPreviewsPending());
  CHECK(meanwhile.pixels == unsculpted.pixels);
  background.waitForProxyPreviews();
  const RgbaImage after = background.render(camera, options);
  CHECK_FALSE(background.proxyPreviewsPending());
  CHECK(background.proxyPreviewBuilds() == 2);
  CHECK(previewOf(background, "left").sculpts == 1);

  // The same image as a renderer that builds in the frame, from the live field.
  PaintingRenderer inFrame(*context, scene);
  const RgbaImage reference = inFrame.render(camera, options);
  CHECK(after.pixels == reference.pixels);
  CHECK(after.pixels != unsculpted.pixels);
}
