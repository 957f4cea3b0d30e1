#include "heavy_sculpt_session.h"

#include "bench_meshes.h"
#include "orbit_script_camera.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "embed/sculpt_tool.h"
#include "util/error.h"

namespace overcoat::bench {
namespace {

constexpr double kDiagonal = 4.0;

// Area-weighted random points on the mesh, with the face normal there.
class SurfaceSampler {
 public:
  explicit SurfaceSampler(const TriangleMesh& mesh) : mesh_(mesh) {
    double total = 0.0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      total += 0.5 * (mesh.corner(t, 1) - mesh.corner(t, 0)).cross(mesh.corner(t, 2) - mesh.corner(t, 0)).norm();
      cumulative_.push_back(total);
    }
  }
  void sample(std::mt19937_64& rng, Vec3& point, Vec3& normal) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double pick = u(rng) * cumulative_.back();
    const std::size_t t = static_cast<std::size_t>(std::lower_bound(cumulative_.begin(), cumulative_.end(), pick) -
                                                   cumulative_.begin());
    double a = u(rng), b = u(rng);
    if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
    const Vec3 p0 = mesh_.corner(t, 0), e1 = mesh_.corner(t, 1) - p0, e2 = mesh_.corner(t, 2) - p0;
    point = p0 + a * e1 + b * e2;
    normal = e1.cross(e2).normalized();
  }

 private:
  const TriangleMesh& mesh_;
  std::vector<double> cumulative_;
};

// A gentle 2D arc of `count` points, `lengthPixels` long, starting at start in direction angle.
std::vector<Vec2> arcPixels(const Vec2& start, double angle, double lengthPixels, double bend, int count) {
  std::vector<Vec2> points;
  Vec2 p = start;
  const double step = lengthPixels / (count - 1);
  for (int i = 0; i < count; ++i) {
    points.push_back(p);
    const double a = angle + bend * (static_cast<double>(i) / (count - 1) - 0.5);
    p += step * Vec2(std::cos(a), std::sin(a));
  }
  return points;
}

}  // namespace

TriangleMesh sessionProxyMesh() {
  TriangleMesh mesh = unitIcosphere(5);
  // Low-frequency bumps, so the proxy is not a sphere the field could guess.
  for (Vec3& v : mesh.vertices)
    v *= 1.0 + 0.08 * std::sin(3.0 * v.x() + 1.0) * std::sin(2.0 * v.y()) + 0.05 * std::cos(4.0 * v.z());
  const Aabb box = mesh.bounds();
  const Vec3 centre = box.center();
  const double scale = kDiagonal / box.diagonal();
  for (Vec3& v : mesh.vertices) v = (v - centre) * scale;
  return mesh;
}

InputScript makeHeavySculptSession(const SessionShape& shape, const std::string& folder) {
  const TriangleMesh mesh = sessionProxyMesh();
  const std::string meshPath = (std::filesystem::path(folder) / "session_proxy.obj").string();
  writeObjFile(mesh, meshPath, "the session's proxy mesh");

  InputScript script;
  ScriptProxy proxy;
  proxy.name = "body";
  proxy.file = "session_proxy.obj";
  proxy.path = meshPath;
  script.proxies.push_back(proxy);
  for (int k = 0; k < 4; ++k)
    script.cameras.push_back(orbitScriptCamera("orbit" + std::to_string(k), M_PI / 2.0 * k + 0.3, 0.35, 4.2));

  std::mt19937_64 rng(shape.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  const auto integer = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi - lo + 1)); };
  const SurfaceSampler surface(mesh);

  // A surface point facing one of the cameras (not grazing), its camera and its image position.
  const auto visiblePoint = [&](std::size_t& cameraIndex, Vec3& pWorld, Vec2& sPixels) {
    for (;;) {
      Vec3 normal;
      surface.sample(rng, pWorld, normal);
      cameraIndex = rng() % script.cameras.size();
      const Camera& cam = script.cameras[cameraIndex].camera;
      if (normal.dot((cam.eye - pWorld).normalized()) < 0.35) continue;
      sPixels = cam.project(pWorld);
      if (sPixels.x() > 20 && sPixels.y() > 20 && sPixels.x() < cam.widthPixels - 20 && sPixels.y() < cam.heightPixels - 20)
        return;
    }
  };
  const auto base = [&](ActionType type, std::size_t cameraIndex, const std::vector<Vec2>& points) {
    ScriptAction a;
    a.type = type;
    a.camera = script.cameras[cameraIndex].name;
    a.proxy = proxy.name;
    a.sPixels = points;
    a.pressure.assign(points.size(), 1.0);
    return a;
  };

  for (std::size_t i = 0; i < shape.sculpts; ++i) {
    std::size_t cam;
    Vec3 p;
    Vec2 s;
    visiblePoint(cam, p, s);
    const double radius = uniform(0.02, 0.06) * kDiagonal;
    const double lengthPixels = uniform(1.0, 3.0) * radius / script.cameras[cam].camera.worldPerPixel(p);
    const double angle = uniform(0.0, 2.0 * M_PI);
    const Vec2 start = s - 0.5 * lengthPixels * Vec2(std::cos(angle), std::sin(angle));
    ScriptAction a = base(ActionType::Sculpt, cam, arcPixels(start, angle, lengthPixels, uniform(-0.8, 0.8), integer(8, 20)));
    a.radiusWorld = radius;
    a.heightWorld = uniform(-0.4, 0.4) * radius;
    script.actions.push_back(std::move(a));
  }

  for (std::size_t i = 0; i < shape.strokes; ++i) {
    std::size_t cam;
    Vec3 p;
    Vec2 s;
    visiblePoint(cam, p, s);
    const Camera& camera = script.cameras[cam].camera;
    const double pick = u(rng);
    const int count = integer(12, 30);
    ScriptAction a;
    if (pick < 0.6) {
      const double lengthPixels = uniform(0.15, 0.6) / camera.worldPerPixel(p);
      const double angle = uniform(0.0, 2.0 * M_PI);
      const Vec2 start = s - 0.5 * lengthPixels * Vec2(std::cos(angle), std::sin(angle));
      a = base(ActionType::Stroke, cam, arcPixels(start, angle, lengthPixels, uniform(-1.0, 1.0), count));
      a.tool.tool = EmbedTool::LevelSet;
      a.tool.level = uniform(0.0, 0.03) * kDiagonal;
    } else {
      // Hair grows away from the object's centre on the image; feathers lie along the form.
      const double lengthPixels = uniform(0.05, 0.2) / camera.worldPerPixel(p);
      const Vec2 outward = s - camera.project(Vec3::Zero());
      const double away = std::atan2(outward.y(), outward.x());
      const bool hair = pick < 0.85;
      const double angle = hair ? away + uniform(-0.5, 0.5) : uniform(0.0, 2.0 * M_PI);
      a = base(ActionType::Stroke, cam, arcPixels(s, angle, lengthPixels, uniform(-0.6, 0.6), count));
      a.tool.tool = hair ? EmbedTool::Hair : EmbedTool::Feather;
      a.tool.level = 0.0;
      a.tool.endLevel = uniform(0.02, 0.05) * kDiagonal;
    }
    a.brush.color = {uniform(0.1, 0.9), uniform(0.1, 0.9), uniform(0.1, 0.9), 1.0};
    a.brush.widthPixels = uniform(4.0, 10.0);
    script.actions.push_back(std::move(a));
  }
  return script;
}

std::vector<SculptStroke> addSurfaceSculpts(ProxyField& field, const TriangleMesh& mesh, std::size_t count,
                                            double radiusLo, double radiusHi, std::uint64_t seed) {
  const SurfaceSampler surface(mesh);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  std::vector<SculptStroke> out;
  for (std::size_t n = 0; n < count; ++n) {
    Vec3 p, normal;
    surface.sample(rng, p, normal);
    const double radius = uniform(radiusLo, radiusHi);
    const int points = 8 + static_cast<int>(u(rng) * 13.0);
    const double step = uniform(1.0, 3.0) * radius / (points - 1);
    const Vec3 side = normal.unitOrthogonal();
    const double angle = uniform(0.0, 2.0 * M_PI), bend = uniform(-0.8, 0.8);
    std::vector<Vec3> centerline;
    for (int i = 0; i < points; ++i) {
      // Two Newton steps onto the zero level of the canvas as it is now.
      for (int k = 0; k < 2; ++k) {
        const FieldSample s = field.sample(p);
        const double g2 = s.gradient.squaredNorm();
        if (g2 > 1e-12) p -= s.value * s.gradient / g2;
      }
      centerline.push_back(p);
      const FieldSample s = field.sample(p);
      const Vec3 up = s.gradient.norm() > 1e-9 ? Vec3(s.gradient.normalized()) : normal;
      const double a = angle + bend * (static_cast<double>(i) / (points - 1) - 0.5);
      Vec3 along = std::cos(a) * side + std::sin(a) * up.cross(side);
      along -= along.dot(up) * up;
      if (along.norm() > 1e-9) p += step * along.normalized();
    }
    SculptStroke s = makeSculptStroke(field, std::move(centerline), uniform(-0.4, 0.4) * radius, radius);
    field.addSculpt(s);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace overcoat::bench
