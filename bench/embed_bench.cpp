// Embedding benchmark (issue 4): a 100-point level-set stroke, and hair and feather strokes
// of 100 points, on a ~100k-triangle proxy carrying 1,000 sculpt strokes; median and p95
// embed time on the exact field and on the warm cache. Prints figures, asserts nothing.
// Goals: <= 5 ms exact, <= 1 ms cached (level-set stroke, this 2-core machine).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bench_meshes.h"
#include "bench_timer.h"
#include "cache/field_cache.h"
#include "embed/stroke_embedder.h"
#include "mesh/mesh_validation.h"

using namespace overcoat;

namespace {

struct Timing {
  double median = 0.0, p95 = 0.0;  // milliseconds
  StrokeEmbedding last;
};

Timing timeEmbedding(const StrokeEmbedder& embedder, const Camera& camera, const ScreenStroke& stroke,
                     const ToolSettings& tool, int repetitions) {
  Timing out;
  out.last = embedder.embed(camera, stroke, tool);  // warm-up (fills the cache's leaves)
  std::vector<double> ms;
  for (int r = 0; r < repetitions; ++r) {
    const double t0 = bench::nowSeconds();
    out.last = embedder.embed(camera, stroke, tool);
    ms.push_back(1e3 * (bench::nowSeconds() - t0));
  }
  std::sort(ms.begin(), ms.end());
  out.median = ms[ms.size() / 2];
  out.p95 = ms[std::min(ms.size() - 1, static_cast<std::size_t>(std::ceil(0.95 * ms.size())) - 1)];
  return out;
}

void print(const char* tool, const char* field, const Timing& t, const ProxyField& exact, double level) {
  std::size_t points = 0, fallbacks = 0, samples = 0;
  int iterations = 0;
  double worst = 0.0;
  for (const EmbeddedStroke& p : t.last.pieces) {
    points += p.size();
    fallbacks += p.fallbacks.size();
    iterations += p.optimization.iterations;
    samples += p.optimization.fieldSamples;
    if (!p.pointsWorld.empty()) {
      const double end = p.problem.targetLevels.back();
      worst = std::max(worst, std::abs(exact.sample(p.pointsWorld.back()).value - end));
      worst = std::max(worst, std::abs(exact.sample(p.pointsWorld.front()).value - level));
    }
  }
  std::printf("%-9s %-7s median %7.2f ms  p95 %7.2f ms  | pieces %zu, points %zu, fallbacks %zu, L-BFGS iterations %d, "
              "optimiser field samples %zu, end-point |f - l| %.1e\n",
              tool, field, t.median, t.p95, t.last.pieces.size(), points, fallbacks, iterations, samples, worst);
}

ScreenStroke arc(const Vec2& c, double r, double a0, double a1, int n) {
  ScreenStroke s;
  s.widthPixels = 6.0;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + (a1 - a0) * i / (n - 1);
    s.sPixels.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
    s.pressure.push_back(1.0);
  }
  return s;
}

ScreenStroke radial(const Vec2& c, double r0, double r1, double angle, int n) {
  ScreenStroke s;
  s.widthPixels = 3.0;
  for (int i = 0; i < n; ++i) {
    const double r = r0 + (r1 - r0) * i / (n - 1);
    s.sPixels.push_back(c + r * Vec2(std::cos(angle), std::sin(angle)));
    s.pressure.push_back(1.0);
  }
  return s;
}

}  // namespace

int main() {
  const int repetitions = 21;
  TriangleMesh mesh = bench::bumpyTorus(320, 160);
  prepareProxyMesh(mesh);
  const std::size_t triangles = mesh.triangles.size();
  ProxyField exact(mesh);
  for (const SculptStroke& s : bench::surfaceSculpts(mesh, 1000, 0.08, 7)) exact.addSculpt(s);

  // Looking down at the torus (ring radius 1 in the xy plane) from 4 units above.
  Camera camera;
  camera.eye = Vec3(0.0, 0.0, 4.0);
  camera.target = Vec3::Zero();
  camera.up = Vec3::UnitY();
  camera.fovYDeg = 40.0;
  camera.widthPixels = 640;
  camera.heightPixels = 480;
  const Vec2 centre(320.0, 240.0);
  const ScreenStroke levelStroke = arc(centre, 180.0, 0.2, 0.2 + 100.0 * M_PI / 180.0, 100);
  const ScreenStroke crossStroke = radial(centre, 182.0, 255.0, 0.7, 100);

  std::printf("embed_bench: %s\n", bench::machineDescription().c_str());
  std::printf("proxy: bumpy torus, %zu triangles, %zu sculpt strokes; %d timed runs each after one warm-up\n\n",
              triangles, exact.sculpts().size(), repetitions);

  FieldCache cache(exact);
  cache.setActiveLevels({0.0, 0.3});
  StrokeEmbedderOptions options;
  options.lengthScaleWorld = 0.5 * exact.meshDistance().bounds().extent().maxCoeff();
  const StrokeEmbedder onExact(exact, options), onCache(cache, options);

  ToolSettings levelSet;
  ToolSettings hair;
  hair.tool = EmbedTool::Hair;
  hair.endLevel = 0.3;
  ToolSettings feather = hair;
  feather.tool = EmbedTool::Feather;

  struct Case {
    const char* name;
    const ScreenStroke& stroke;
    const ToolSettings& tool;
  };
  for (const Case& c : {Case{"level_set", levelStroke, levelSet}, Case{"hair", crossStroke, hair},
                        Case{"feather", crossStroke, feather}}) {
    print(c.name, "exact", timeEmbedding(onExact, camera, c.stroke, c.tool, repetitions), exact, c.tool.level);
    print(c.name, "cached", timeEmbedding(onCache, camera, c.stroke, c.tool, repetitions), exact, c.tool.level);
  }
  const FieldCacheStats st = cache.stats();
  std::printf("\ncache: voxel %.4g, %llu leaves filled, %.1f MB, hit rate %.3f, fill %.2f s\n", cache.voxelSize(),
              static_cast<unsigned long long>(st.leavesFilled), st.bytes / 1e6, st.hitRate(), st.fillSeconds);
  return 0;
}
