#include "scale_painting.h"

#include <cmath>
#include <filesystem>
#include <random>

#include "bench_meshes.h"
#include "orbit_script_camera.h"

namespace overcoat::bench {
namespace {

// Where the ray meets the sphere of `radius` about the origin first, if it does.
bool hitSphere(const Ray& ray, double radius, Vec3& hitWorld) {
  const double b = ray.origin.dot(ray.direction);
  const double c = ray.origin.squaredNorm() - radius * radius;
  const double disc = b * b - c;
  if (disc < 0.0) return false;
  const double t = -b - std::sqrt(disc);
  if (t <= 0.0) return false;
  hitWorld = ray.origin + t * ray.direction;
  return true;
}

std::vector<ScriptCamera> orbitCameras() {
  std::vector<ScriptCamera> cameras;
  for (int k = 0; k < 6; ++k)
    cameras.push_back(orbitScriptCamera("orbit" + std::to_string(k), M_PI / 3.0 * k + 0.2, k % 2 == 0 ? 0.3 : -0.2, 4.0));
  return cameras;
}

}  // namespace

Painting makeScalePainting(std::size_t strokeCount, const std::string& folder, std::uint64_t seed) {
  const std::string meshPath = (std::filesystem::path(folder) / "scale_proxy.obj").string();
  writeObjFile(unitIcosphere(5), meshPath, "the scale painting's proxy mesh");

  Painting painting;
  ScriptProxy proxy;
  proxy.name = "sphere";
  proxy.file = "scale_proxy.obj";
  proxy.path = std::filesystem::absolute(meshPath).lexically_normal().string();
  painting.input.proxies.push_back(proxy);
  painting.input.cameras = orbitCameras();
  painting.input.seed = seed;
  painting.input.actions.reserve(strokeCount);
  painting.strokes.reserve(strokeCount);

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  const char* shapes[] = {"round", "soft", "flat", "bristle", "square"};
  while (painting.strokes.size() < strokeCount) {
    const ScriptCamera& view = painting.input.cameras[rng() % painting.input.cameras.size()];
    const Camera& camera = view.camera;
    ToolSettings tool;
    const double pick = u(rng);
    tool.tool = pick < 0.6 ? EmbedTool::LevelSet : pick < 0.85 ? EmbedTool::Hair : EmbedTool::Feather;
    tool.level = tool.tool == EmbedTool::LevelSet ? uniform(0.0, 0.1) : 0.0;
    tool.endLevel = tool.tool == EmbedTool::LevelSet ? tool.level : uniform(0.07, 0.17);
    tool.jitter.seed = rng() >> 11;

    // Start on the near side, away from the silhouette, so every ray meets its level.
    const Vec3 toEye = camera.eye.normalized();
    Vec3 onSphere;
    do {
      onSphere = Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    } while (onSphere.squaredNorm() > 1.0 || onSphere.squaredNorm() < 1e-6 ||
             onSphere.normalized().dot(toEye) < 0.45);
    const Vec2 start = camera.project(onSphere.normalized());
    const int count = 12 + static_cast<int>(rng() % 19);
    const double length = uniform(16.0, 30.0), angle = uniform(0.0, 2.0 * M_PI), bend = uniform(-0.8, 0.8);

    ScriptAction action;
    action.type = ActionType::Stroke;
    action.camera = view.name;
    action.proxy = proxy.name;
    action.tool = tool;
    action.hasJitter = true;
    action.brush.color = {uniform(0.1, 0.9), uniform(0.1, 0.9), uniform(0.1, 0.9), uniform(0.6, 1.0)};
    action.brush.widthPixels = uniform(4.0, 12.0);
    action.brush.shape = shapes[rng() % 5];

    PaintingStroke stroke;
    bool missed = false;
    Vec2 p = start;
    for (int i = 0; i < count && !missed; ++i) {
      const double t = static_cast<double>(i) / (count - 1);
      const double pressure = 0.55 + 0.45 * std::sin(M_PI * (0.15 + 0.7 * t));
      const double level = tool.level + (tool.endLevel - tool.level) * t;
      const Ray ray = camera.rayThrough(p);
      Vec3 hit;
      missed = !hitSphere(ray, 1.0 + level, hit);
      action.sPixels.push_back(p);
      action.pressure.push_back(pressure);
      stroke.pointsWorld.push_back(hit);
      stroke.rays.push_back(ray.direction);
      stroke.widthWorld.push_back(action.brush.widthPixels * pressure * camera.worldPerPixel(hit));
      stroke.pressure.push_back(pressure);
      stroke.sPixels.push_back(p);
      const double a = angle + bend * (t - 0.5);
      p += length / (count - 1) * Vec2(std::cos(a), std::sin(a));
    }
    if (missed) continue;  // near the silhouette: draw another
    stroke.action = painting.input.actions.size();
    stroke.seq = painting.strokes.size() + 1;
    stroke.proxy = proxy.name;
    stroke.camera = view.name;
    stroke.tool = tool;
    stroke.brush = action.brush;
    painting.input.actions.push_back(std::move(action));
    painting.strokes.push_back(std::move(stroke));
  }
  return painting;
}

}  // namespace overcoat::bench
