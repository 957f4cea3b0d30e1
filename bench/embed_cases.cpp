#include "embed_cases.h"

#include <cmath>
#include <memory>
#include <string>

#include "bench_meshes.h"
#include "cache/field_cache.h"
#include "embed/stroke_embedder.h"
#include "mesh/mesh_validation.h"

namespace overcoat::bench {
namespace {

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

// Looking down at the torus (ring radius 1 in the xy plane) from 4 units above, 640x480.
Camera topCamera() {
  Camera camera;
  camera.eye = Vec3(0.0, 0.0, 4.0);
  camera.target = Vec3::Zero();
  camera.up = Vec3::UnitY();
  camera.fovYDeg = 40.0;
  camera.widthPixels = 640;
  camera.heightPixels = 480;
  return camera;
}

// The four configurations of one tool: {exact, cached} x {0, 1,000 sculpt strokes}. The
// headline (the case name) is cached with 1,000 sculpt strokes against exact with 1,000.
BenchResults embedCase(const std::string& caseName, const ToolSettings& tool, const ScreenStroke& stroke,
                       const BenchOptions& options) {
  const int reps = options.quick ? 2 : 11;
  TriangleMesh mesh = bumpyTorus(320, 160);
  prepareProxyMesh(mesh);
  const Camera camera = topCamera();
  BenchResults out;
  for (const std::size_t sculptCount : {std::size_t{1000}, std::size_t{0}}) {
    ProxyField exact(mesh);
    for (const SculptStroke& s : surfaceSculpts(mesh, sculptCount, 0.08, 7)) exact.addSculpt(s);
    FieldCache cache(exact);
    cache.setActiveLevels({0.0, 0.3});
    StrokeEmbedderOptions eo;
    eo.lengthScaleWorld = 0.5 * exact.meshDistance().bounds().extent().maxCoeff();
    const StrokeEmbedder onExact(exact, eo), onCache(cache, eo);
    RepeatStats stats[2];
    StrokeEmbedding last[2];
    FieldCacheStats before, after;
    for (int k = 0; k < 2; ++k) {
      const StrokeEmbedder& embedder = k == 0 ? onExact : onCache;
      // One warm-up: it also fills the cache's leaves, so "cached" means a warm cache.
      last[k] = embedder.embed(camera, stroke, tool);
      before = cache.stats();
      stats[k] = repeatSeconds(0, reps, [&] { last[k] = embedder.embed(camera, stroke, tool); }).scaled(1e3);
      after = cache.stats();
    }
    // The same stroke on a fresh cache each time, fills included: a stroke in a place no
    // stroke was painted before, as most strokes of a session are.
    std::vector<double> freshTimes;
    std::uint64_t freshVoxels = 0;
    for (int r = 0; r < reps; ++r) {
      FieldCache fresh(exact);
      fresh.setActiveLevels({0.0, 0.3});
      const StrokeEmbedder onFresh(fresh, eo);
      const double t0 = nowSeconds();
      onFresh.embed(camera, stroke, tool);
      freshTimes.push_back((nowSeconds() - t0) * 1e3);
      freshVoxels += fresh.stats().voxelsFilled;
    }
    // Per timed stroke on the warm cache: where its samples were answered.
    const auto perStroke = [&](std::uint64_t a, std::uint64_t b) { return double(b - a) / reps; };
    const nlohmann::json cacheUse = {{"hits", perStroke(before.hits, after.hits)},
                                     {"misses", perStroke(before.misses, after.misses)},
                                     {"exact_fallbacks", perStroke(before.exactFallbacks, after.exactFallbacks)},
                                     {"feature_fallbacks", perStroke(before.featureFallbacks, after.featureFallbacks)},
                                     {"voxels_filled", perStroke(before.voxelsFilled, after.voxelsFilled)}};
    const std::string suffix = sculptCount == 0 ? "0_sculpts" : "1000_sculpts";
    for (int k = 0; k < 2; ++k) {
      std::size_t points = 0, fallbacks = 0;
      int iterations = 0;
      for (const EmbeddedStroke& p : last[k].pieces) {
        points += p.size();
        fallbacks += p.fallbacks.size();
        iterations += p.optimization.iterations;
      }
      const bool headline = k == 1 && sculptCount == 1000;
      BenchResult r = timedResult(headline ? caseName : caseName + "." + (k == 0 ? "exact_" : "cached_") + suffix,
                                  stats[k], "ms/stroke", 1);
      if (k == 1) {
        r.peer = "exact field, same stroke and sculpts";
        r.peerValue = stats[0].median;
      }
      r.extra = {{"field", k == 0 ? "exact" : "cached (warm)"},
                 {"sculpt_strokes", sculptCount},
                 {"input_points", stroke.sPixels.size()},
                 {"pieces", last[k].pieces.size()},
                 {"points", points},
                 {"fallbacks", fallbacks},
                 {"lbfgs_iterations", iterations}};
      std::size_t samples = 0;
      for (const EmbeddedStroke& p : last[k].pieces) samples += p.optimization.fieldSamples;
      r.extra["optimizer_field_samples"] = samples;
      if (k == 1) r.extra["cache_per_stroke"] = cacheUse;
      out.push_back(r);
    }
    BenchResult fresh = timedResult(caseName + ".cached_fresh_" + suffix, statsOf(freshTimes), "ms/stroke", 1);
    fresh.peer = "exact field, same stroke and sculpts";
    fresh.peerValue = stats[0].median;
    fresh.extra = {{"field", "cached, a fresh cache per stroke (fills paid)"},
                   {"sculpt_strokes", sculptCount},
                   {"voxels_filled_per_stroke", double(freshVoxels) / reps}};
    out.push_back(fresh);
  }
  return out;
}

const Vec2 kCentre(320.0, 240.0);

}  // namespace

BenchResults embedLevelSetCase(const BenchOptions& options) {
  return embedCase("embed.level_set", ToolSettings{}, arc(kCentre, 180.0, 0.2, 0.2 + 100.0 * M_PI / 180.0, 100),
                   options);
}

BenchResults embedHairCase(const BenchOptions& options) {
  ToolSettings hair;
  hair.tool = EmbedTool::Hair;
  hair.endLevel = 0.3;
  return embedCase("embed.hair", hair, radial(kCentre, 182.0, 255.0, 0.7, 100), options);
}

BenchResults embedFeatherCase(const BenchOptions& options) {
  ToolSettings feather;
  feather.tool = EmbedTool::Feather;
  feather.endLevel = 0.3;
  return embedCase("embed.feather", feather, radial(kCentre, 182.0, 255.0, 0.7, 100), options);
}

}  // namespace overcoat::bench
