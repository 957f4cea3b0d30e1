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
#include "render/render_camera.h"
#include "render/render_scene.h"
#include "render/rgba_image.h"

namespace overcoat::test {

inline RenderCamera testCamera(const Vec3& eye = Vec3(0, 0, 5), int w = 160, int h = 120, double fovYDeg = 40.0) {
  RenderCamera c;
  c.name = "front";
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
RenderStroke paintStroke(const RenderCamera& camera, const std::vector<Eigen::Vector2d>& sPixels, double widthPixels,
                         const Vec4& color, int seq, DepthAlongRay&& depthOf, BrushShape shape = BrushShape::RoundHard) {
  RenderStroke s;
  s.seq = seq;
  s.color = color;
  s.brush.shape = shape;
  for (const Eigen::Vector2d& px : sPixels) {
    const Vec3 o = camera.rayOrigin(px), d = camera.rayDirection(px);
    const std::optional<double> t = depthOf(o, d);
    if (!t) continue;
    const Vec3 p = o + *t * d;
    s.pointsWorld.push_back(p);
    s.raysWorld.push_back(d);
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
inline auto atViewDepth(const RenderCamera& camera, double depth) {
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

inline nlohmann::json vec3Json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

inline nlohmann::json cameraJson(const RenderCamera& c) {
  return {{"name", c.name}, {"eye", vec3Json(c.eye)}, {"target", vec3Json(c.target)}, {"up", vec3Json(c.up)},
          {"projection", c.projection == RenderProjection::Perspective ? "perspective" : "orthographic"},
          {"fov_y_deg", c.fovYDeg}, {"ortho_height", c.orthoHeight}, {"width", c.widthPixels},
          {"height", c.heightPixels}};
}

inline nlohmann::json strokeJson(const RenderStroke& s) {
  nlohmann::json points = nlohmann::json::array(), rays = nlohmann::json::array();
  for (const Vec3& p : s.pointsWorld) points.push_back(vec3Json(p));
  for (const Vec3& d : s.raysWorld) rays.push_back(vec3Json(d));
  return {{"seq", s.seq}, {"points", points}, {"rays", rays}, {"width", s.widthWorld}, {"pressure", s.pressure},
          {"color", {s.color[0], s.color[1], s.color[2], s.color[3]}},
          {"brush", {{"shape", brushShapeName(s.brush.shape)}}}};
}

// An overcoat-painting v1 document with these cameras and strokes.
inline nlohmann::json paintingJson(const std::vector<RenderCamera>& cameras, const std::vector<RenderStroke>& strokes) {
  nlohmann::json doc = {{"format", "overcoat-painting"}, {"version", 1}, {"cameras", nlohmann::json::array()},
                        {"strokes", nlohmann::json::array()}};
  for (const RenderCamera& c : cameras) doc["cameras"].push_back(cameraJson(c));
  for (const RenderStroke& s : strokes) doc["strokes"].push_back(strokeJson(s));
  return doc;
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
