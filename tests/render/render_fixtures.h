#pragma once
// Small paintings with known answers for the renderer tests: strokes placed by
// unprojecting known pixels onto known surfaces from a known camera, exactly as the
// embedder places them (every point on its painting ray, width = pixels at that depth).

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "render/gl_context.h"
#include "geometry/camera.h"
#include "paint/document_canvas.h"
#include "paint/painting.h"
#include "render/render_scene.h"
#include "render/rgba_image.h"

namespace overcoat::test {

// Attaches the fields of the scene's proxies (no sculpts) as the app and the CLI do: from a
// canvas that loaded them. Throws the loader's error for a visible proxy that cannot load.
inline void attachTestProxyFields(RenderScene& scene) {
  DocumentState state;
  state.proxies = scene.proxies;
  DocumentCanvas canvas;
  canvas.sync(state);
  attachProxyFields(scene, canvas, true);
}

inline Camera testCamera(const Vec3& eye = Vec3(0, 0, 5), int w = 160, int h = 120, double fovYDeg = 40.0) {
  Camera c;
  c.eye = eye;
  c.target = Vec3::Zero();
  c.up = Vec3::UnitY();
  c.fovYDeg = fovYDeg;
  c.widthPixels = w;
  c.heightPixels = h;
  return c;
}

// A stroke painted in `camera` through image points `sPixels` (pixels) with `widthPixels`,
// each point placed on its ray where `depthOf(ray origin, direction)` says (world units
// along the ray); empty optional = the ray misses.
template <typename DepthAlongRay>
RenderStroke paintStroke(const Camera& camera, const std::vector<Eigen::Vector2d>& sPixels, double widthPixels,
                         const Vec4& color, int seq, DepthAlongRay&& depthOf, BrushShape shape = BrushShape::RoundHard) {
  RenderStroke s;
  s.seq = seq;
  s.color = color;
  s.brush.shape = shape;
  for (const Eigen::Vector2d& px : sPixels) {
    const Ray ray = camera.rayThrough(px);
    const std::optional<double> t = depthOf(ray.origin, ray.direction);
    if (!t) continue;
    const Vec3 p = ray.at(*t);
    s.pointsWorld.push_back(p);
    s.raysWorld.push_back(ray.direction);
    s.widthWorld.push_back(widthPixels / camera.pixelsPerWorld(camera.viewDepth(p)));
    s.pressure.push_back(1.0);
  }
  return s;
}

// Ray parameter of the first hit with the sphere |x - c| = r, or empty.
inline auto sphereHit(const Vec3& center, double radius, bool farSide = false) {
  return [=](const Vec3& o, const Vec3& d) -> std::optional<double> {
    const Vec3 oc = o - center;
    const double b = oc.dot(d), c = oc.squaredNorm() - radius * radius, disc = b * b - c;
    if (disc < 0.0) return std::nullopt;
    return farSide ? -b + std::sqrt(disc) : -b - std::sqrt(disc);
  };
}

// Ray parameter where the ray reaches view depth `depth` of `camera`.
inline auto atViewDepth(const Camera& camera, double depth) {
  return [=](const Vec3& o, const Vec3& d) -> std::optional<double> {
    return (depth - camera.viewDepth(o)) / d.dot(camera.forward());
  };
}

// A straight run of image points from a to b, `count` of them.
inline std::vector<Eigen::Vector2d> imageLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int count) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < count; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / (count - 1)));
  return out;
}

// A valid painting (the paint module's model) with these named cameras and these strokes,
// each painted in the first camera on the proxy "canvas" (data/meshes/sphere.obj) by an
// input action of its own. The stroke's colour alpha times its opacity is the brush alpha.
inline Painting testPainting(const std::vector<ScriptCamera>& cameras, const std::vector<RenderStroke>& strokes) {
  Painting painting;
  ScriptProxy canvas;
  canvas.name = "canvas";
  canvas.file = canvas.path = std::string(OVERCOAT_DATA_DIR) + "/meshes/sphere.obj";
  painting.input.proxies = {canvas};
  painting.input.cameras = cameras;
  const Camera& camera = cameras.front().camera;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const RenderStroke& r = strokes[i];
    PaintingStroke s;
    s.action = i;
    s.seq = static_cast<std::size_t>(r.seq);
    s.proxy = canvas.name;
    s.camera = cameras.front().name;
    s.brush.color = {r.color[0], r.color[1], r.color[2], r.color[3] * r.opacity};
    s.brush.shape = brushShapeName(r.brush.shape);
    s.pointsWorld = r.pointsWorld;
    s.rays = r.raysWorld;
    s.widthWorld = r.widthWorld;
    s.pressure = r.pressure;
    ScriptAction action;
    action.camera = s.camera;
    action.proxy = s.proxy;
    action.brush = s.brush;
    for (std::size_t k = 0; k < r.size(); ++k) {
      s.sPixels.push_back(camera.project(r.pointsWorld[k]));
      action.sPixels.push_back(s.sPixels.back());
      action.pressure.push_back(r.pressure[k]);
    }
    painting.input.actions.push_back(action);
    painting.strokes.push_back(std::move(s));
  }
  return painting;
}

// Saves the painting as `path` (proxy files relative to its folder) and returns the path.
inline std::string writePainting(const std::filesystem::path& path, const std::vector<ScriptCamera>& cameras,
                                 const std::vector<RenderStroke>& strokes) {
  savePainting(testPainting(cameras, strokes), path.string());
  return path.string();
}

// A fresh folder under the temp directory for one test.
inline std::filesystem::path scratchFolder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("overcoat_render_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string writeJson(const std::filesystem::path& path, const nlohmann::json& j) {
  std::ofstream(path) << j.dump(1);
  return path.string();
}

// Straight colour 0..255 of pixel (x, y) on an opaque image.
inline Eigen::Vector4d pixel(const RgbaImage& image, int x, int y) {
  const auto p = image.at(x, y);
  return {double(p[0]), double(p[1]), double(p[2]), double(p[3])};
}

// Which pixels differ from the background by more than `threshold` (0..255, any channel).
inline std::vector<char> coverageMask(const RgbaImage& image, const Eigen::Vector4d& background, double threshold = 64) {
  std::vector<char> mask(static_cast<std::size_t>(image.width) * image.height, 0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      mask[static_cast<std::size_t>(y) * image.width + x] = (pixel(image, x, y) - background).cwiseAbs().maxCoeff() > threshold;
  return mask;
}

// The headless context every GL test uses: OSMesa (llvmpipe), as in CI.
inline std::unique_ptr<GlContext> testContext() { return createHeadlessContext(GlBackend::OsMesa); }

}  // namespace overcoat::test
