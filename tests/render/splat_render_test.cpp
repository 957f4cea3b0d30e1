// Headless (OSMesa, llvmpipe) renders with known answers: colours, coverage against the 2D
// input, stroke order on one surface and across surfaces, perspective width, and the over
// operator on premultiplied alpha.

#include <catch2/catch.hpp>
#include <cstdlib>
#include <random>

#include "render/egl_context.h"
#include "render/gl_error.h"
#include "render/painting_renderer.h"
#include "render/render_target.h"
#include "render/splat_generator.h"
#include "render/splat_renderer.h"
#include "render_fixtures.h"

using namespace overcoat;
using test::imageLine;
using test::paintStroke;
using test::pixel;
using test::sphereHit;
using test::testCamera;

namespace {

const Eigen::Vector4d kWhite(255, 255, 255, 255);

RgbaImage renderScene(GlContext& context, const RenderScene& scene, const Camera& camera,
                      const RenderOptions& options = {}) {
  PaintingRenderer renderer(context, scene);
  return renderer.render(camera, options);
}

// Thickness in pixels of a black stroke on white in column x: its coverage summed down
// the column, so anti-aliased edges count by how much they are covered.
double thicknessAt(const RgbaImage& image, int x) {
  double n = 0.0;
  for (int y = 0; y < image.height; ++y) n += (255.0 - pixel(image, x, y)[0]) / 255.0;
  return n;
}

// How far two images of the same size are apart, per channel, in 8-bit levels.
struct ImageDifference {
  int worst = 0;
  double mean = 0.0;
  std::size_t over16 = 0;  // channels off by more than 16
};

ImageDifference differenceOf(const RgbaImage& a, const RgbaImage& b) {
  ImageDifference out;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const int d = std::abs(int(a.pixels[i]) - int(b.pixels[i]));
    out.worst = std::max(out.worst, d);
    sum += d;
    out.over16 += d > 16;
  }
  out.mean = a.pixels.empty() ? 0.0 : sum / static_cast<double>(a.pixels.size());
  return out;
}

}  // namespace

TEST_CASE("A single stroke renders its colour where it was painted, and nothing elsewhere", "[render][gl]") {
  auto context = test::testContext();
  const Camera camera = testCamera(Vec3(0, 0, 5), 160, 120);
  RenderScene scene;
  scene.cameras = {{"front", camera}};
  scene.strokes = {paintStroke(camera, imageLine({30, 60}, {130, 60}, 8), 10.0, Vec4(0.9, 0.2, 0.1, 1.0), 1,
                               sphereHit(Vec3::Zero(), 2.0))};
  REQUIRE(scene.strokes[0].size() == 8);
  const RgbaImage image = renderScene(*context, scene, camera);
  REQUIRE(image.width == 160);
  for (int x : {40, 80, 120}) {
    INFO("x = " << x);
    const Eigen::Vector4d c = pixel(image, x, 60);
    CHECK(c[0] == Approx(0.9 * 255).margin(2));
    CHECK(c[1] == Approx(0.2 * 255).margin(2));
    CHECK(c[2] == Approx(0.1 * 255).margin(2));
    CHECK(c[3] == 255);
  }
  CHECK(pixel(image, 80, 20) == kWhite);   // above the stroke
  CHECK(pixel(image, 80, 100) == kWhite);  // below
  CHECK(pixel(image, 10, 60) == kWhite);   // before its start
}

TEST_CASE("From its painting camera a painting covers its 2D input strokes and little else", "[render][gl]") {
  auto context = test::testContext();
  const Camera camera = testCamera(Vec3(0.3, 0.4, 5), 200, 150);
  // 2D input: wavy strokes with varying pressure, embedded on a sphere (as the level set tool
  // does for level 0): every point on its ray, width = width_px * pressure at its depth.
  std::vector<RenderStroke> strokes;
  std::vector<ScreenSplatStroke> input;
  for (int k = 0; k < 6; ++k) {
    std::vector<Eigen::Vector2d> px;
    std::vector<double> pressure;
    for (int i = 0; i < 14; ++i) {
      px.emplace_back(50.0 + 7.5 * i, 35.0 + 16.0 * k + 6.0 * std::sin(0.6 * i + k));
      pressure.push_back(0.6 + 0.4 * std::sin(0.25 * i));
    }
    const double widthPx = 5.0 + k;
    RenderStroke s = paintStroke(camera, px, widthPx, Vec4(0.1 * k, 0.3, 0.8, 1), k + 1, sphereHit(Vec3::Zero(), 2.0),
                                 BrushShape::RoundSoft);
    REQUIRE(s.size() == px.size());
    ScreenSplatStroke in;
    in.color = s.color;
    in.brush = s.brush;
    in.depthKey = static_cast<float>(-k);
    for (std::size_t i = 0; i < px.size(); ++i) {
      s.widthWorld[i] *= pressure[i];
      s.pressure[i] = pressure[i];
      in.sPixels.push_back(px[i]);
      in.diameterPixels.push_back(widthPx * pressure[i]);
    }
    strokes.push_back(s);
    input.push_back(in);
  }
  RenderScene scene;
  scene.strokes = strokes;
  const RgbaImage painted = renderScene(*context, scene, camera);

  // The 2D input drawn directly with the same brushes, through the same splat pipeline.
  RenderTarget target(context->gl(), camera.widthPixels, camera.heightPixels);
  SplatRenderer splats(context->gl());
  target.bind();
  context->gl().ClearColor(1, 1, 1, 1);
  context->gl().Clear(GL_COLOR_BUFFER_BIT);
  const SplatList direct = generateScreenSplats(input, camera.widthPixels, camera.heightPixels, {});
  std::vector<std::uint32_t> order(direct.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  splats.draw(direct, order, camera.widthPixels, camera.heightPixels);
  const RgbaImage reference = target.readPixels();

  const std::vector<char> a = test::coverageMask(painted, kWhite), b = test::coverageMask(reference, kWhite);
  std::size_t both = 0, onlyPainted = 0, onlyInput = 0, inputPixels = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    both += a[i] && b[i];
    onlyPainted += a[i] && !b[i];
    onlyInput += !a[i] && b[i];
    inputPixels += b[i];
  }
  INFO("input " << inputPixels << " px, both " << both << ", only painted " << onlyPainted << ", only input " << onlyInput);
  REQUIRE(inputPixels > 2000);
  CHECK(double(both) / double(both + onlyPainted + onlyInput) > 0.95);
  CHECK(double(onlyPainted) < 0.03 * double(inputPixels));
  CHECK(double(onlyInput) < 0.03 * double(inputPixels));
}

TEST_CASE("On one surface the later stroke is on top in the painting view", "[render][gl]") {
  auto context = test::testContext();
  const Camera camera = testCamera(Vec3(0, 0, 5), 160, 120);
  // A horizontal and a vertical stroke crossing at the image centre, on a sphere.
  const RenderStroke horizontal = paintStroke(camera, imageLine({40, 60}, {120, 60}, 9), 12.0, Vec4(1, 0, 0, 1), 1,
                                              sphereHit(Vec3::Zero(), 2.0));
  const RenderStroke vertical = paintStroke(camera, imageLine({80, 20}, {80, 100}, 9), 12.0, Vec4(0, 0, 1, 1), 2,
                                            sphereHit(Vec3::Zero(), 2.0));
  REQUIRE(horizontal.size() == 9);
  REQUIRE(vertical.size() == 9);
  for (bool verticalLater : {true, false}) {
    RenderScene scene;
    scene.strokes = {horizontal, vertical};
    scene.strokes[0].seq = verticalLater ? 1 : 2;
    scene.strokes[1].seq = verticalLater ? 2 : 1;
    const RgbaImage image = renderScene(*context, scene, camera);
    const Eigen::Vector4d c = pixel(image, 80, 60);
    INFO("vertical painted later: " << verticalLater << ", centre " << c.transpose());
    CHECK(c[verticalLater ? 2 : 0] > 250);
    CHECK(c[verticalLater ? 0 : 2] < 5);
  }
}

TEST_CASE("Adding a stroke changes no pixel outside its own footprint", "[render][gl]") {
  // C is the painting's constant, so a new stroke's sequence number moves no other key,
  // whichever way it shifts the splats.
  auto context = test::testContext();
  const Camera camera = testCamera(Vec3(0, 0, 5), 160, 120);
  const SplatOrder order = GENERATE(SplatOrder::PaintingRay, SplatOrder::ViewAxis);
  INFO("splat order " << splatOrderName(order));
  RenderScene scene;
  scene.splatOrder = order;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(30, 130), y(20, 100);
  for (int i = 1; i <= 40; ++i)  // crossing strokes on the front and the back of a sphere
    scene.strokes.push_back(paintStroke(camera, imageLine({x(rng), y(rng)}, {x(rng), y(rng)}, 6), 6.0,
                                        Vec4(i % 3 == 0, i % 3 == 1, i % 3 == 2, 0.8), i,
                                        sphereHit(Vec3::Zero(), 1.5, i % 4 == 0)));
  const RgbaImage before = renderScene(*context, scene, camera);
  const RenderStroke added = paintStroke(camera, imageLine({50, 40}, {110, 80}, 5), 8.0, Vec4(1, 1, 0, 1), 41,
                                         sphereHit(Vec3::Zero(), 1.5));
  scene.strokes.push_back(added);
  const RgbaImage after = renderScene(*context, scene, camera);

  // The footprint: every pixel within a splat's radius (plus a pixel of anti-aliasing).
  const SplatList own = generateSplats({added}, camera, {});
  REQUIRE(own.size() > 20);
  int outside = 0, changedOutside = 0, changedInside = 0;
  for (int py = 0; py < after.height; ++py)
    for (int px = 0; px < after.width; ++px) {
      bool inside = false;
      for (const SplatInstance& s : own.splats) {
        const double dx = px + 0.5 - s.xPixels, dy = py + 0.5 - s.yPixels, r = s.radiusPixels + 1.5;
        if (dx * dx + dy * dy <= r * r) inside = true;
      }
      const bool changed = pixel(before, px, py) != pixel(after, px, py);
      if (inside) {
        changedInside += changed;
      } else {
        ++outside;
        changedOutside += changed;
      }
    }
  CHECK(outside > 10000);
  CHECK(changedInside > 100);  // the stroke is drawn
  CHECK(changedOutside == 0);
}

TEST_CASE("A one-frame render that frees its memory and its strokes as it goes draws the same pixels",
          "[render][gl]") {
  auto context = test::testContext();
  const Camera camera = testCamera(Vec3(0, 0, 5), 160, 120);
  RenderScene scene;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(30, 130), y(20, 100);
  for (int i = 1; i <= 30; ++i)
    scene.strokes.push_back(paintStroke(camera, imageLine({x(rng), y(rng)}, {x(rng), y(rng)}, 6), 6.0,
                                        Vec4(i % 3 == 0, i % 3 == 1, i % 3 == 2, 0.8), i,
                                        sphereHit(Vec3::Zero(), 1.5, i % 4 == 0)));
  const RgbaImage kept = renderScene(*context, scene, camera);
  RenderOptions oneFrame;
  oneFrame.keepFrameMemory = false;
  bool called = false;
  oneFrame.onSplatsMade = [&] {
    called = true;
    std::vector<RenderStroke>().swap(scene.strokes);
  };
  PaintingRenderer renderer(*context, scene);
  const RgbaImage freed = renderer.render(camera, oneFrame);
  CHECK(called);
  CHECK(scene.strokes.empty());
  REQUIRE(freed.width == kept.width);
  CHECK(freed.pixels == kept.pixels);
}

TEST_CASE("Across surfaces the nearer one wins, from the front and from behind", "[render][gl]") {
  auto context = test::testContext();
  const Camera front = testCamera(Vec3(0, 0, 5), 160, 120);
  const Camera back = testCamera(Vec3(0, 0, -5), 160, 120);
  // Red on the sphere's front, painted from the front; green on its back, painted from behind.
  // Both cover the image centre of either camera.
  const RenderStroke red = paintStroke(front, imageLine({50, 60}, {110, 60}, 7), 14.0, Vec4(1, 0, 0, 1), 1,
                                       sphereHit(Vec3::Zero(), 1.5));
  const RenderStroke green = paintStroke(back, imageLine({50, 60}, {110, 60}, 7), 14.0, Vec4(0, 1, 0, 1), 2,
                                         sphereHit(Vec3::Zero(), 1.5));
  REQUIRE(red.size() == 7);
  REQUIRE(green.size() == 7);
  for (bool redLater : {false, true}) {
    RenderScene scene;
    scene.strokes = {red, green};
    scene.strokes[0].seq = redLater ? 2 : 1;
    scene.strokes[1].seq = redLater ? 1 : 2;
    INFO("red painted later: " << redLater);
    const Eigen::Vector4d fromFront = pixel(renderScene(*context, scene, front), 80, 60);
    CHECK(fromFront[0] > 250);
    CHECK(fromFront[1] < 5);
    const Eigen::Vector4d fromBehind = pixel(renderScene(*context, scene, back), 80, 60);
    CHECK(fromBehind[1] > 250);
    CHECK(fromBehind[0] < 5);
  }
}

TEST_CASE("The width shrinks with distance as perspective says", "[render][gl]") {
  auto context = test::testContext();
  const Camera camera = testCamera(Vec3(0, 0, 5), 200, 200, 40.0);
  // The same world-width stroke at view depth 3 and at depth 6, both centred on row 100.
  const double widthWorld = 0.3;
  const auto stroke = [&](double depth, double x0, double x1) {
    RenderStroke s = paintStroke(camera, imageLine({x0, 100}, {x1, 100}, 5), 1.0, Vec4(0, 0, 0, 1), 1,
                                 test::atViewDepth(camera, depth));
    s.widthWorld.assign(s.size(), widthWorld);
    return s;
  };
  RenderScene scene;
  scene.strokes = {stroke(3.0, 20, 90), stroke(6.0, 110, 180)};
  const RgbaImage image = renderScene(*context, scene, camera);
  const double near = thicknessAt(image, 55), far = thicknessAt(image, 145);
  const double expectedNear = widthWorld * camera.pixelsPerWorld(3.0), expectedFar = widthWorld * camera.pixelsPerWorld(6.0);
  INFO("near " << near << " px (expected " << expectedNear << "), far " << far << " px (expected " << expectedFar << ")");
  // Within a pixel: overlapping splats darken the anti-aliased rim a little (under half a
  // pixel a side), as stamped brushes do.
  CHECK(near == Approx(expectedNear).margin(1.0));
  CHECK(far == Approx(expectedFar).margin(1.0));
  CHECK(near / far == Approx(2.0).epsilon(0.08));
}

TEST_CASE("Premultiplied over gives the expected colour for two known splats", "[render][gl]") {
  auto context = test::testContext();
  const GlFunctions& gl = context->gl();
  RenderTarget target(gl, 64, 64);
  SplatRenderer renderer(gl);
  const auto splat = [](double r, double g, double b, double a) {
    SplatInstance s;
    s.xPixels = 32.0f;
    s.yPixels = 32.0f;
    s.radiusPixels = 20.0f;
    s.brushLayer = static_cast<std::uint32_t>(BrushShape::Square);
    const double c[4] = {r * a, g * a, b * a, a};
    for (int k = 0; k < 4; ++k) s.rgbaPremultiplied[k] = static_cast<std::uint16_t>(std::lround(c[k] * 65535));
    return s;
  };
  const std::vector<SplatInstance> two = {splat(1, 0, 0, 0.5), splat(0, 0, 1, 0.5)};  // red, then blue on top

  SECTION("over an opaque white background") {
    target.bind();
    gl.ClearColor(1, 1, 1, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    renderer.drawInstances(two, 64, 64);
    const Eigen::Vector4d c = pixel(target.readPixels(), 32, 32);
    // red over white: (1, .5, .5); blue (premultiplied (0, 0, .5, .5)) over that: (.5, .25, .75).
    CHECK(c[0] == Approx(0.5 * 255).margin(1.5));
    CHECK(c[1] == Approx(0.25 * 255).margin(1.5));
    CHECK(c[2] == Approx(0.75 * 255).margin(1.5));
    CHECK(c[3] == 255);
  }
  SECTION("over a transparent background, the result stays premultiplied") {
    target.bind();
    gl.ClearColor(0, 0, 0, 0);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    renderer.drawInstances(two, 64, 64);
    const Eigen::Vector4d c = pixel(target.readPixels(), 32, 32);
    // (.5, 0, 0, .5) then (0, 0, .5, .5) + .5 * (.5, 0, 0, .5) = (.25, 0, .5, .75).
    CHECK(c[0] == Approx(0.25 * 255).margin(1.5));
    CHECK(c[1] == Approx(0).margin(1));
    CHECK(c[2] == Approx(0.5 * 255).margin(1.5));
    CHECK(c[3] == Approx(0.75 * 255).margin(1.5));
    CHECK(pixel(target.readPixels(), 2, 2) == Eigen::Vector4d::Zero());
  }
}

TEST_CASE("Proxies and centerlines draw over the painting, an unreadable proxy is a clear error", "[render][gl]") {
  auto context = test::testContext();
  const Camera camera = testCamera(Vec3(0, 0, 5), 120, 90);
  RenderScene scene;
  scene.strokes = {paintStroke(camera, imageLine({20, 45}, {100, 45}, 6), 6.0, Vec4(0, 0, 0, 1), 1,
                               sphereHit(Vec3::Zero(), 2.0))};
  REQUIRE(scene.strokes[0].size() == 6);
  ScriptProxy ball;
  ball.name = "ball";
  ball.file = "sphere.obj";
  ball.path = std::string(OVERCOAT_DATA_DIR) + "/meshes/sphere.obj";
  scene.proxies = {ball};
  test::attachTestProxyFields(scene);
  PaintingRenderer renderer(*context, scene);
  RenderOptions plain;
  plain.background = Vec4(0, 0, 0, 1);
  const RgbaImage without = renderer.render(camera, plain);
  RenderOptions proxies = plain;
  proxies.showProxies = true;
  proxies.showStrokes = false;
  const RgbaImage with = renderer.render(camera, proxies);
  // The sphere (radius 1 at distance 5) covers the centre, not the corner.
  CHECK(pixel(with, 60, 35)[2] > 30);
  CHECK(pixel(with, 2, 2) == Eigen::Vector4d(0, 0, 0, 255));
  CHECK(pixel(without, 60, 35) == Eigen::Vector4d(0, 0, 0, 255));
  REQUIRE(renderer.proxyPreviews().size() == 1);
  CHECK(renderer.proxyPreviews()[0].previewTriangles == renderer.proxyPreviews()[0].baseTriangles);

  RenderOptions lines = plain;
  lines.showStrokes = false;
  lines.showCenterlines = true;
  scene.strokes[0].color = Vec4(1, 1, 0, 1);
  PaintingRenderer lineRenderer(*context, scene);
  const RgbaImage centerlines = lineRenderer.render(camera, lines);
  int yellowRows = 0;
  for (int y = 40; y <= 50; ++y) yellowRows += pixel(centerlines, 60, y)[0] > 200 && pixel(centerlines, 60, y)[1] > 200;
  CHECK(yellowRows >= 1);
  CHECK(yellowRows <= 2);  // a one-pixel line, not the 6-pixel stroke

  // The renderer reads no file: a proxy that cannot be loaded fails where its fields are
  // attached, naming the file.
  RenderScene missing = scene;
  missing.proxies[0].path = "/nonexistent/ball.obj";
  CHECK_THROWS_WITH(test::attachTestProxyFields(missing), Catch::Contains("/nonexistent/ball.obj"));

  // A proxy the painting hides is not previewed, and its file may be missing.
  RenderScene hidden = missing;
  hidden.proxies[0].visible = false;
  test::attachTestProxyFields(hidden);
  CHECK(hidden.proxyFields.empty());
  PaintingRenderer hiddenRenderer(*context, hidden);
  const RgbaImage none = hiddenRenderer.render(camera, proxies);
  CHECK(hiddenRenderer.proxyPreviews().empty());
  CHECK(pixel(none, 60, 35) == Eigen::Vector4d(0, 0, 0, 255));
}

TEST_CASE("Point sprites, instanced quads and the tile compositor, textured and analytic masks, draw the same pixels",
          "[render][gl]") {
  auto context = test::testContext();
  const GlFunctions& gl = context->gl();
  const int w = 200, h = 150;
  RenderTarget target(gl, w, h);
  // Every brush, rotated, from sub-pixel to bigger than a point may be (llvmpipe: 255 px),
  // some centred off the image so that only part of them shows.
  std::vector<SplatInstance> splats;
  std::uint32_t state = 12345;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / 16777216.0;
  };
  for (int i = 0; i < 400; ++i) {
    SplatInstance s;
    s.xPixels = static_cast<float>(-30.0 + 260.0 * next());
    s.yPixels = static_cast<float>(-30.0 + 210.0 * next());
    s.radiusPixels = static_cast<float>(i % 97 == 0 ? 180.0 : 0.5 + 14.0 * next() * next());
    s.angleRadians = static_cast<float>(6.28 * next());
    s.brushLayer = static_cast<std::uint32_t>(i % kBrushShapeCount);
    const double a = 0.1 + 0.5 * next();
    for (int c = 0; c < 3; ++c) s.rgbaPremultiplied[c] = static_cast<std::uint16_t>(65535 * a * next());
    s.rgbaPremultiplied[3] = static_cast<std::uint16_t>(65535 * a);
    splats.push_back(s);
  }
  const auto renderOf = [&](const std::vector<SplatInstance>& input, SplatPrimitive primitive, BrushMaskSource masks,
                            std::size_t* drawCalls, float opaqueAlpha = SplatRendererOptions{}.compositorOpaqueAlpha) {
    SplatRendererOptions options;
    options.primitive = primitive;
    options.masks = masks;
    options.compositorOpaqueAlpha = opaqueAlpha;
    SplatRenderer renderer(gl, options);
    target.bind();
    gl.ClearColor(1, 1, 1, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    renderer.drawInstances(input, w, h);
    *drawCalls = renderer.lastDrawCalls();
    return target.readPixels();
  };
  const auto render = [&](SplatPrimitive primitive, BrushMaskSource masks, std::size_t* drawCalls,
                          float opaqueAlpha = SplatRendererOptions{}.compositorOpaqueAlpha) {
    return renderOf(splats, primitive, masks, drawCalls, opaqueAlpha);
  };
  std::size_t calls = 0;
  const RgbaImage reference = render(SplatPrimitive::InstancedQuads, BrushMaskSource::Textured, &calls);
  CHECK(calls == 1);
  struct Variant {
    SplatPrimitive primitive;
    BrushMaskSource masks;
    double meanLimit;   // mean |difference| per channel, 0..255
    int worstLimit;
    float opaqueAlpha = SplatRendererOptions{}.compositorOpaqueAlpha;
  };
  // Same masks: only the faint blurred rim of minified textures differs (a quad clips it at
  // its edge, a point's square does not). Analytic masks anti-alias over exactly one pixel
  // where textures blur by their mip level, so rims differ by a few levels more.
  for (const Variant& v : {Variant{SplatPrimitive::PointSprites, BrushMaskSource::Textured, 0.05, 16},
                           Variant{SplatPrimitive::InstancedQuads, BrushMaskSource::Analytic, 1.0, 64},
                           Variant{SplatPrimitive::PointSprites, BrushMaskSource::Analytic, 1.0, 64},
                           // One 8-bit rounding per pixel instead of one per layer, and pixels
                           // left unfinished once opaque (or not: opaque alpha above 1).
                           Variant{SplatPrimitive::TileCompositor, BrushMaskSource::Analytic, 1.0, 64},
                           Variant{SplatPrimitive::TileCompositor, BrushMaskSource::Analytic, 1.0, 64, 2.0f}}) {
    const RgbaImage image = render(v.primitive, v.masks, &calls, v.opaqueAlpha);
    if (v.primitive == SplatPrimitive::PointSprites) CHECK(calls > 1);  // the 180-px splats went as quads, in order
    if (v.primitive == SplatPrimitive::TileCompositor) CHECK(calls == 1);
    const ImageDifference d = differenceOf(image, reference);
    INFO(splatPrimitiveName(v.primitive) << " + " << brushMaskSourceName(v.masks) << ": largest difference " << d.worst
                                         << ", mean " << d.mean << ", " << d.over16 << " channels off by > 16");
    CHECK(d.mean < v.meanLimit);
    CHECK(d.worst <= v.worstLimit);
    CHECK(d.over16 < image.pixels.size() / 100);
  }

  // With the same masks, compositing a tile in registers differs from blending layer after
  // layer only by the 8-bit rounding of each layer, and by what lies behind opaque pixels.
  const RgbaImage points = render(SplatPrimitive::PointSprites, BrushMaskSource::Analytic, &calls);
  for (const float opaqueAlpha : {2.0f, SplatRendererOptions{}.compositorOpaqueAlpha}) {
    const ImageDifference d =
        differenceOf(render(SplatPrimitive::TileCompositor, BrushMaskSource::Analytic, &calls, opaqueAlpha), points);
    INFO("opaque alpha " << opaqueAlpha << ": largest difference " << d.worst << ", mean " << d.mean);
    CHECK(d.mean < 0.5);
    CHECK(d.worst <= 6);
  }

  // Opaque splats piled deep, so that most pixels stop early: what the stop leaves out must
  // not show (a stop too soon, or one that skipped nearer splats, would).
  {
    std::vector<SplatInstance> pile;
    for (int i = 0; i < 300; ++i) {
      SplatInstance p;
      p.xPixels = static_cast<float>(20.0 + 160.0 * next());
      p.yPixels = static_cast<float>(15.0 + 120.0 * next());
      p.radiusPixels = static_cast<float>(10.0 + 20.0 * next());
      p.brushLayer = static_cast<std::uint32_t>(i % 2 ? BrushShape::RoundHard : BrushShape::Square);
      for (int c = 0; c < 3; ++c) p.rgbaPremultiplied[c] = static_cast<std::uint16_t>(65535 * next());
      p.rgbaPremultiplied[3] = 65535;
      pile.push_back(p);
    }
    const ImageDifference d =
        differenceOf(renderOf(pile, SplatPrimitive::TileCompositor, BrushMaskSource::Analytic, &calls),
                     renderOf(pile, SplatPrimitive::PointSprites, BrushMaskSource::Analytic, &calls));
    INFO("opaque pile: largest difference " << d.worst << ", mean " << d.mean);
    CHECK(d.mean < 0.5);
    CHECK(d.worst <= 8);
  }

  // What Auto picks can be named from outside, for a whole CLI or app run.
  CHECK(parseSplatPrimitive("tile_compositor", "x") == SplatPrimitive::TileCompositor);
  CHECK(parseSplatPrimitive("point_sprites", "x") == SplatPrimitive::PointSprites);
  CHECK_THROWS_WITH(parseSplatPrimitive("triangles", "OVERCOAT_SPLAT_PRIMITIVE"),
                    Catch::Contains("OVERCOAT_SPLAT_PRIMITIVE") && Catch::Contains("triangles"));
  // The compositor evaluates its masks whatever is asked.
  SplatRendererOptions texturedTiles;
  texturedTiles.primitive = SplatPrimitive::TileCompositor;
  texturedTiles.masks = BrushMaskSource::Textured;
  CHECK(SplatRenderer(gl, texturedTiles).masks() == BrushMaskSource::Analytic);
  // The variable as the run found it is put back afterwards.
  const char* before = std::getenv("OVERCOAT_SPLAT_PRIMITIVE");
  const std::string saved = before ? before : "";
  GLint major = 0, minor = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  unsetenv("OVERCOAT_SPLAT_PRIMITIVE");
  if (isSoftwareRenderer(gl) && (major > 4 || (major == 4 && minor >= 3)))
    CHECK(SplatRenderer(gl).primitive() == SplatPrimitive::TileCompositor);
  setenv("OVERCOAT_SPLAT_PRIMITIVE", "point_sprites", 1);
  CHECK(SplatRenderer(gl).primitive() == SplatPrimitive::PointSprites);
  setenv("OVERCOAT_SPLAT_PRIMITIVE", "triangles", 1);
  CHECK_THROWS_WITH(SplatRenderer(gl), Catch::Contains("OVERCOAT_SPLAT_PRIMITIVE"));
  if (before) setenv("OVERCOAT_SPLAT_PRIMITIVE", saved.c_str(), 1);
  else unsetenv("OVERCOAT_SPLAT_PRIMITIVE");
}

TEST_CASE("The EGL backend renders what OSMesa renders (where an EGL display exists)", "[render][gl]") {
  CHECK(parseGlBackend("osmesa", "x") == GlBackend::OsMesa);
  CHECK(parseGlBackend("egl", "x") == GlBackend::Egl);
  CHECK_THROWS_WITH(parseGlBackend("vulkan", "OVERCOAT_GL_BACKEND"), Catch::Contains("OVERCOAT_GL_BACKEND"));
  if (!eglBackendAvailable()) {
    WARN("this build has no EGL backend; skipped");
    return;
  }
  std::unique_ptr<GlContext> egl;
  try {
    egl = createHeadlessContext(GlBackend::Egl);
  } catch (const GlError& e) {
    WARN(std::string("no EGL display here (") + e.what() + "); skipped");
    return;
  }
  CHECK(egl->backendName() == "egl");
  const Camera camera = testCamera(Vec3(0, 0, 5), 96, 64);
  RenderScene scene;
  scene.strokes = {paintStroke(camera, imageLine({20, 32}, {76, 32}, 6), 9.0, Vec4(0.2, 0.6, 0.9, 1), 1,
                               sphereHit(Vec3::Zero(), 2.0), BrushShape::RoundSoft)};
  const RgbaImage viaEgl = renderScene(*egl, scene, camera);
  egl.reset();
  auto osmesa = test::testContext();
  const RgbaImage viaOsMesa = renderScene(*osmesa, scene, camera);
  int worst = 0;
  for (std::size_t i = 0; i < viaEgl.pixels.size(); ++i) worst = std::max(worst, std::abs(int(viaEgl.pixels[i]) - int(viaOsMesa.pixels[i])));
  CHECK(worst <= 2);
  CHECK(pixel(viaEgl, 48, 32)[2] > 200);
}
