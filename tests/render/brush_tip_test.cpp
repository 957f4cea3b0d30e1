// Brush tip images: the loader (alpha or grey as coverage, resampling against a brute-force
// box mean, clear errors), the render scene (tips indexed per painting, missing ones named
// or reported), and every primitive stamping a tip as a CPU sampling of the image says.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "paint/painting.h"
#include "render/brush_tip_image.h"
#include "render/png_writer.h"
#include "render/render_scene.h"
#include "render/render_target.h"
#include "render/splat_renderer.h"
#include "render_fixtures.h"
#include "temp_folder.h"
#include "util/error.h"

using namespace overcoat;

namespace {

// An asymmetric tip: coverage rises left to right, with a hole above the middle, so a flip
// or a transposition shows.
std::uint8_t tipCoverage(int i, int j, int size) {
  const double u = (i + 0.5) / size, v = (j + 0.5) / size;
  if (std::hypot(u - 0.5, v - 0.3) < 0.12) return 0;
  return static_cast<std::uint8_t>(std::lround(255.0 * u));
}

// As a grey image (alpha opaque), or as white with the coverage in alpha.
std::string writeTip(const test::TempFolder& folder, const std::string& name, int size, bool inAlpha) {
  RgbaImage image(size, size);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const std::uint8_t c = tipCoverage(i, j, size);
      std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(j) * size + i) * 4];
      p[0] = p[1] = p[2] = inAlpha ? 255 : c;
      p[3] = inAlpha ? c : 255;
    }
  const std::string path = folder.file(name);
  writePngAtomic(path, image);
  return path;
}

// GL's sampling of level 0: bilinear between texel centres, zero past the border.
double sampleBilinear(const BrushTexture& t, double s, double r) {
  const double x = s * t.sizePixels - 0.5, y = r * t.sizePixels - 0.5;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  const auto at = [&](int i, int j) {
    return i < 0 || j < 0 || i >= t.sizePixels || j >= t.sizePixels ? 0.0 : t.at(i, j);
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

}  // namespace

TEST_CASE("a brush tip's coverage is its alpha, or its grey, resampled by the box mean", "[render][tip]") {
  const test::TempFolder folder("tip");
  const BrushTexture grey = loadBrushTip(writeTip(folder, "grey.png", 128, false), 128);
  const BrushTexture alpha = loadBrushTip(writeTip(folder, "alpha.png", 128, true), 128);
  REQUIRE(grey.sizePixels == 128);
  CHECK(grey.coverage == alpha.coverage);
  for (int j = 0; j < 128; j += 7)
    for (int i = 0; i < 128; i += 5) CHECK(int(grey.coverage[static_cast<std::size_t>(j) * 128 + i]) == tipCoverage(i, j, 128));
  // 256 texels to 128: each texel the mean of its 2x2 block (rounded), by brute force.
  const std::string big = writeTip(folder, "big.png", 256, false);
  const BrushTexture down = loadBrushTip(big, 128);
  int worst = 0;
  for (int j = 0; j < 128; ++j)
    for (int i = 0; i < 128; ++i) {
      const double mean = (tipCoverage(2 * i, 2 * j, 256) + tipCoverage(2 * i + 1, 2 * j, 256) +
                           tipCoverage(2 * i, 2 * j + 1, 256) + tipCoverage(2 * i + 1, 2 * j + 1, 256)) / 4.0;
      worst = std::max(worst, std::abs(int(down.coverage[static_cast<std::size_t>(j) * 128 + i]) - int(std::lround(mean))));
    }
  CHECK(worst <= 1);
}

TEST_CASE("a brush tip that cannot be read is a clear error naming its file", "[render][tip]") {
  const test::TempFolder folder("tip");
  CHECK_THROWS_AS(loadBrushTip(folder.file("missing.png"), 128), IoError);
  CHECK_THROWS_WITH(loadBrushTip(folder.file("missing.png"), 128), Catch::Contains("missing.png"));
  std::ofstream(folder.file("text.png")) << "not an image\n";
  CHECK_THROWS_AS(loadBrushTip(folder.file("text.png"), 128), FormatError);
  CHECK_THROWS_WITH(loadBrushTip(folder.file("text.png"), 128), Catch::Contains("text.png"));
  RgbaImage wide(kMaxBrushTipPixels + 1, 1);
  writePngAtomic(folder.file("wide.png"), wide);
  CHECK_THROWS_WITH(loadBrushTip(folder.file("wide.png"), 128), Catch::Contains("at most"));
  CHECK_THROWS_AS(loadBrushTip(writeTip(folder, "ok.png", 16, false), 4), ArgumentError);

  // A chunk whose length runs past the file's end (stb_image would first grow its buffer to
  // the 2 GB it claims: fuzz finding 12), and a file cut short, are refused by place.
  std::string png;
  {
    std::ifstream in(writeTip(folder, "whole.png", 16, false), std::ios::binary);
    png.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t idat = png.find("IDAT");
  REQUIRE(idat != std::string::npos);
  std::string claims = png;
  claims.replace(idat - 4, 4, std::string("\x7f\xff\xff\xf0", 4));
  std::ofstream(folder.file("claims.png"), std::ios::binary) << claims;
  CHECK_THROWS_WITH(loadBrushTip(folder.file("claims.png"), 128),
                    Catch::Contains("claims.png") && Catch::Contains("byte " + std::to_string(idat - 4)) &&
                        Catch::Contains("the PNG chunk 'IDAT' claims 2147483632 bytes, beyond the file's end"));
  std::ofstream(folder.file("cut.png"), std::ios::binary) << png.substr(0, idat + 10);
  CHECK_THROWS_WITH(loadBrushTip(folder.file("cut.png"), 128), Catch::Contains("cut.png") && Catch::Contains("beyond the file's end"));
  CHECK(loadBrushTip(folder.file("whole.png"), 16).sizePixels == 16);
  // An empty IDAT chunk before the data (legal, and no data) reads as the image without it:
  // stb_image would copy its zero bytes to a null buffer (UBSan, fuzz finding 13).
  std::string empty = png;
  empty.insert(idat - 4, std::string("\0\0\0\0IDAT\x35\xaf\x06\x1e", 12));
  std::ofstream(folder.file("empty_idat.png"), std::ios::binary) << empty;
  CHECK(loadBrushTip(folder.file("empty_idat.png"), 16).coverage == loadBrushTip(folder.file("whole.png"), 16).coverage);
}

TEST_CASE("the render scene indexes each painting's tips once and names a missing one", "[render][tip]") {
  const test::TempFolder folder("tip");
  const std::string tip = writeTip(folder, "tip.png", 64, false), other = writeTip(folder, "other.png", 32, true);
  Painting painting;
  ScriptCamera camera;
  camera.name = "front";
  painting.input.cameras.push_back(camera);
  for (int k = 0; k < 3; ++k) {
    PaintingStroke s;
    s.seq = static_cast<std::size_t>(k + 1);
    s.camera = "front";
    s.pointsWorld = {Vec3(0, 0, 0), Vec3(0.1, 0, 0)};
    s.rays = {Vec3(0, 0, -1), Vec3(0, 0, -1)};
    s.widthWorld = {0.05, 0.05};
    s.pressure = {1, 1};
    s.brush.tip = k == 1 ? "" : k == 2 ? other : tip;
    painting.strokes.push_back(s);
  }
  painting.strokes.push_back(painting.strokes[0]);  // the first tip again
  const RenderScene scene = renderSceneFromPainting(painting, "p.json");
  REQUIRE(scene.brushTips.size() == 2);
  CHECK(scene.brushTipFiles == std::vector<std::string>{tip, other});
  CHECK(scene.strokes[0].brush.tip == 0);
  CHECK(scene.strokes[1].brush.tip == -1);
  CHECK(scene.strokes[2].brush.tip == 1);
  CHECK(scene.strokes[3].brush.tip == 0);
  CHECK(scene.brushTips[1].coverage == loadBrushTip(other, kBrushTipTexturePixels).coverage);
  // Rebuilt with the scene before: the same images (taken from it, the files unchanged).
  const RenderScene again = renderSceneFromPainting(painting, "p.json", false, &scene);
  CHECK(again.brushTips[0].coverage == scene.brushTips[0].coverage);
  CHECK(again.brushTips[1].coverage == scene.brushTips[1].coverage);

  painting.strokes[2].brush.tip = folder.file("gone.png");
  painting.strokes.pop_back();
  try {
    renderSceneFromPainting(painting, "p.json");
    FAIL("a missing tip was drawn");
  } catch (const FormatError& e) {
    const std::string what = e.what();
    CHECK(what.find("p.json") != std::string::npos);
    CHECK(what.find("strokes[2].brush.tip") != std::string::npos);
    CHECK(what.find("gone.png") != std::string::npos);
  }
  const RenderScene lenient = renderSceneFromPainting(painting, "p.json", true);
  CHECK(lenient.strokes[2].brush.tip == -1);  // drawn with its shape
  REQUIRE(lenient.brushTipErrors.size() == 1);
  CHECK(lenient.brushTipErrors[0].find("gone.png") != std::string::npos);
}

TEST_CASE("every primitive stamps a tip image as sampling it on the CPU says", "[render][gl][tip]") {
  const test::TempFolder folder("tip");
  const BrushTexture tip = loadBrushTip(writeTip(folder, "tip.png", 128, false), kBrushTipTexturePixels);
  auto context = test::testContext();
  const GlFunctions& gl = context->gl();
  const int w = 220, h = 200;
  RenderTarget target(gl, w, h);
  // One large splat (texels per pixel under 1: level 0 alone), rotated, half opaque red.
  SplatInstance s;
  s.xPixels = 110.3f;
  s.yPixels = 96.7f;
  s.radiusPixels = 80.0f;
  s.angleRadians = 0.5f;
  s.brushLayer = static_cast<std::uint32_t>(kBrushShapeCount + kMaxBrushTips - 1);
  s.rgbaPremultiplied[0] = s.rgbaPremultiplied[3] = 32768;

  // The expected image over black: coverage at the pixel centre's brush coordinates.
  const double c = std::cos(s.angleRadians), sn = std::sin(s.angleRadians);
  const auto expectedRed = [&](int x, int y) {
    const double dx = x + 0.5 - s.xPixels, dy = y + 0.5 - s.yPixels;
    const double u = (c * dx + sn * dy) / s.radiusPixels, v = (-sn * dx + c * dy) / s.radiusPixels;
    return 0.5 * sampleBilinear(tip, 0.5 + 0.5 * u, 0.5 + 0.5 * v) * 255.0;
  };
  struct Variant {
    SplatPrimitive primitive;
    BrushMaskSource masks;
  };
  for (const Variant v : {Variant{SplatPrimitive::InstancedQuads, BrushMaskSource::Textured},
                          Variant{SplatPrimitive::InstancedQuads, BrushMaskSource::Analytic},
                          Variant{SplatPrimitive::PointSprites, BrushMaskSource::Analytic},
                          Variant{SplatPrimitive::TileCompositor, BrushMaskSource::Analytic}}) {
    INFO(splatPrimitiveName(v.primitive) << " " << brushMaskSourceName(v.masks));
    SplatRendererOptions options;
    options.primitive = v.primitive;
    options.masks = v.masks;
    SplatRenderer renderer(gl, options);
    // The tip in the last layer the compositor's five bits hold, blank tips before it.
    std::vector<BrushTexture> tips(kMaxBrushTips, tip);
    for (std::size_t k = 0; k + 1 < tips.size(); ++k) std::fill(tips[k].coverage.begin(), tips[k].coverage.end(), 0);
    renderer.setBrushTips(tips);
    target.bind();
    gl.ClearColor(0, 0, 0, 0);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    renderer.drawInstances(std::span<const SplatInstance>(&s, 1), w, h);
    const RgbaImage image = target.readPixels();
    double sum = 0.0, covered = 0.0;
    int worst = 0, far = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double want = expectedRed(x, y);
        const int d = static_cast<int>(std::lround(std::abs(image.at(x, y)[0] - want)));
        sum += d;
        covered += image.at(x, y)[0];
        worst = std::max(worst, d);
        if (d > 4) ++far;
      }
    INFO("mean |difference| " << sum / (w * h) << ", worst " << worst << ", pixels off by more than 4: " << far);
    CHECK(covered > 0.1 * 127.5 * w * h);  // the tip shows in the image
    CHECK(sum / (w * h) < 1.0);  // half a level is the reference's own rounding
    CHECK(far < w * h / 200);  // the hole's and the border's rims, where filtering differs

    // A tip-less painting again: the programs without tips draw the shapes as a fresh renderer.
    renderer.setBrushTips({});
    SplatInstance round = s;
    round.brushLayer = static_cast<std::uint32_t>(BrushShape::RoundSoft);
    const auto drawn = [&](SplatRenderer& r) {
      target.bind();
      gl.Clear(GL_COLOR_BUFFER_BIT);
      r.drawInstances(std::span<const SplatInstance>(&round, 1), w, h);
      return target.readPixels().pixels;
    };
    SplatRenderer fresh(gl, options);
    CHECK(drawn(renderer) == drawn(fresh));
  }
  CHECK_THROWS_AS(SplatRenderer(gl).setBrushTips(std::vector<BrushTexture>(kMaxBrushTips + 1, tip)), ArgumentError);
}

TEST_CASE("a small tip splat samples the mip level GL itself would pick", "[render][gl][tip]") {
  const test::TempFolder folder("tip-lod");
  // Stripes 3 texels wide: each mip level blurs them more, and at level 0 a splat this
  // small would alias them (8 texels a pixel against a period of 6).
  RgbaImage stripes(128, 128);
  for (int j = 0; j < 128; ++j)
    for (int i = 0; i < 128; ++i) {
      std::uint8_t* p = &stripes.pixels[(static_cast<std::size_t>(j) * 128 + i) * 4];
      p[0] = p[1] = p[2] = (i / 3) % 2 ? 255 : 0;
      p[3] = 255;
    }
  writePngAtomic(folder.file("stripes.png"), stripes);
  const BrushTexture tip = loadBrushTip(folder.file("stripes.png"), kBrushTipTexturePixels);
  auto context = test::testContext();
  const GlFunctions& gl = context->gl();
  const int w = 64, h = 64;
  RenderTarget target(gl, w, h);
  const auto render = [&](SplatPrimitive primitive, BrushMaskSource masks, float radius) {
    SplatRendererOptions options;
    options.primitive = primitive;
    options.masks = masks;
    SplatRenderer renderer(gl, options);
    renderer.setBrushTips({tip});
    SplatInstance s;
    s.xPixels = 32.37f;
    s.yPixels = 31.81f;
    s.radiusPixels = radius;
    s.brushLayer = static_cast<std::uint32_t>(kBrushShapeCount);
    s.rgbaPremultiplied[0] = s.rgbaPremultiplied[3] = 65535;
    target.bind();
    gl.ClearColor(0, 0, 0, 0);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    renderer.drawInstances(std::span<const SplatInstance>(&s, 1), w, h);
    return target.readPixels();
  };
  const auto meanDifference = [&](const RgbaImage& a, const RgbaImage& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
    return sum / (w * h);
  };
  // Several sizes, centred off the pixel grid: the compositor's explicit level must match
  // GL's own choice from the derivatives at each (a level off by one shows at some).
  for (const float radius : {5.3f, 8.0f, 11.7f, 19.0f}) {
    const RgbaImage textured = render(SplatPrimitive::InstancedQuads, BrushMaskSource::Textured, radius);
    const RgbaImage compositor = render(SplatPrimitive::TileCompositor, BrushMaskSource::Analytic, radius);
    const double diff = meanDifference(textured, compositor);
    INFO("radius " << radius << " px: mean difference, compositor against GL's own mip choice: " << diff);
    CHECK(diff < 0.5);
  }
  // At 16 px across (8 texels a pixel, level 3) the stripes are nearly grey: level 0 would
  // jump between 0 and 255 from pixel to pixel.
  const RgbaImage small = render(SplatPrimitive::TileCompositor, BrushMaskSource::Analytic, 8.0f);
  int lo = 255, hi = 0;
  for (int y = 28; y < 36; ++y)
    for (int x = 28; x < 36; ++x) {
      lo = std::min(lo, int(small.at(x, y)[0]));
      hi = std::max(hi, int(small.at(x, y)[0]));
    }
  INFO("red in the middle of the small splat: " << lo << ".." << hi);
  CHECK(hi - lo < 100);
  CHECK(lo > 60);
}
