#include "cache_cases.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "bench_meshes.h"
#include "heavy_sculpt_session.h"
#include "cache/band_points.h"
#include "cache/eager_narrow_band.h"
#include "cache/field_cache.h"
#include "embed/cached_embedding.h"
#include "embed/stroke_embedder.h"
#include "field/canvas_scene.h"
#include "mesh/mesh_validation.h"
#include "paint/input_script.h"

namespace overcoat::bench {
namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

// Microseconds per sample over `points` on the calling thread.
template <typename Sample>
RepeatStats microsPerSample(const std::vector<Vec3>& points, int reps, Sample&& sample) {
  volatile double sink = 0.0;
  const RepeatStats s = repeatSeconds(1, reps, [&] {
    double local = 0.0;
    for (const Vec3& p : points) local += sample(p);
    sink = sink + local;
  });
  return s.scaled(1e6 / static_cast<double>(points.size()));
}

}  // namespace

BenchResults cacheSampleCase(const BenchOptions& options) {
  const std::size_t count = options.quick ? 3000 : 20000;
  const int reps = options.quick ? 3 : 7;
  TriangleMesh mesh = bumpyTorus(320, 160);
  prepareProxyMesh(mesh);
  const ProxyField field(mesh);
  FieldCache cache(field);
  const double h = cache.voxelSize();
  const BandPoints band = sampleBandPoints(field, 0.0, cache.bandHalfWidthVoxels() * h, count, 7);
  const std::vector<Vec3>& pts = band.pointsWorld;

  std::vector<FieldSample> out;
  const double fillStart = nowSeconds();
  cache.sampleBatch(pts, out);  // fills the leaves: the sample figures are of a warm cache
  const double coldBatchSeconds = nowSeconds() - fillStart;
  std::vector<double> err(pts.size());
  std::size_t flips = 0, flipsBeyondTolerance = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    err[i] = std::abs(out[i].value - band.samples[i].value) / h;
    if ((out[i].value < 0) != (band.samples[i].value < 0)) {
      ++flips;
      if (std::abs(band.samples[i].value) > cache.toleranceVoxels() * h) ++flipsBeyondTolerance;
    }
  }

  // Coherent: each point then nine neighbours within half a voxel (an optimizer's iterations).
  std::vector<Vec3> coherent;
  for (std::size_t i = 0; i < std::min<std::size_t>(pts.size(), 4000); ++i)
    for (int k = 0; k < 10; ++k)
      coherent.push_back(pts[i] + 0.5 * h * Vec3(std::sin(1.3 * k + i), std::cos(0.7 * k + i), std::sin(2.1 * k)));
  cache.sampleBatch(coherent, out);

  BenchResults results;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const RepeatStats exact = microsPerSample(pts, reps, [&](const Vec3& p) { return field.sample(p).value; });
    const RepeatStats cached = microsPerSample(pts, reps, [&](const Vec3& p) { return cache.sample(p).value; });
    BenchResult r = timedResult("cache.sample", cached, "us/sample", 1);
    r.peer = "exact field, same random band points";
    r.peerValue = exact.median;
    r.extra = {{"mesh", "bumpy torus"},
               {"triangles", mesh.triangles.size()},
               {"points", pts.size()},
               {"voxel_world", h},
               {"band_voxels", cache.bandHalfWidthVoxels()},
               {"speedup", exact.median / cached.median},
               {"cold_batch_s", coldBatchSeconds}};
    results.push_back(r);

    FieldQueryHint hint;
    const RepeatStats exactCoherent =
        microsPerSample(coherent, reps, [&](const Vec3& p) { return field.sample(p, &hint).value; });
    const RepeatStats cachedCoherent =
        microsPerSample(coherent, reps, [&](const Vec3& p) { return cache.sample(p).value; });
    BenchResult c = timedResult("cache.sample.coherent", cachedCoherent, "us/sample", 1);
    c.peer = "exact field with a query hint, same coherent points";
    c.peerValue = exactCoherent.median;
    c.extra = {{"speedup", exactCoherent.median / cachedCoherent.median}};
    results.push_back(c);
  }
  {
    const int threads = tbb::info::default_concurrency();
    const RepeatStats batch =
        repeatSeconds(1, reps, [&] { cache.sampleBatch(pts, out); }).scaled(1e6 / static_cast<double>(pts.size()));
    const RepeatStats exactBatch =
        repeatSeconds(1, reps, [&] { field.sampleBatch(pts, out); }).scaled(1e6 / static_cast<double>(pts.size()));
    BenchResult b = timedResult("cache.sample.batch", batch, "us/sample", threads);
    b.peer = "exact field sampleBatch, same threads";
    b.peerValue = exactBatch.median;
    results.push_back(b);
  }
  BenchResult e = plainResult("cache.sample.p99_error", percentile(err, 0.99), "voxels");
  e.peer = "cache tolerance";
  e.peerValue = cache.toleranceVoxels();
  e.extra = {{"p50", percentile(err, 0.5)}, {"max", percentile(err, 1.0)}};
  results.push_back(e);
  // A flip counts where the exact value is farther from 0 than the tolerance: with every
  // error within it, closer points may take either sign (they are within 0.05 voxel of the
  // surface); those are reported beside it, as all_flips.
  BenchResult f = plainResult("cache.sample.sign_flips", static_cast<double>(flipsBeyondTolerance), "samples");
  f.extra = {{"all_flips", flips}, {"within_tolerance_of_zero", flips - flipsBeyondTolerance}, {"of", pts.size()},
             {"tolerance_voxels", cache.toleranceVoxels()}, {"feature_fallbacks", cache.stats().featureFallbacks}};
  results.push_back(f);
  return results;
}

BenchResults cacheLazyVsEagerCase(const BenchOptions& options) {
  const std::string scriptPath = std::string(OVERCOAT_DATA_DIR) + "/demos/tree/input.json";
  const InputScript script = loadInputScript(scriptPath);
  const std::size_t actions = options.quick ? std::min<std::size_t>(60, script.actions.size()) : script.actions.size();

  CanvasScene scene;
  for (const ScriptProxy& p : script.proxies) scene.addProxy(p.name, p.path, p.worldFromMesh);
  // One lazy cache per proxy over the levels the script paints on (as replay does).
  std::map<std::string, std::unique_ptr<FieldCache>> caches;
  std::map<std::string, std::set<double>> levels;
  for (const ScriptProxy& p : script.proxies) levels[p.name] = {0.0};
  for (std::size_t i = 0; i < actions; ++i) {
    const ScriptAction& a = script.actions[i];
    levels[a.proxy].insert(a.tool.level);
    if (a.tool.crossesLevels()) levels[a.proxy].insert(a.tool.endLevel);
  }

  const auto embedAction = [&](std::size_t i) {
    const ScriptAction& a = script.actions[i];
    const ProxyField& exact = *scene.find(a.proxy)->field;
    FieldCache& cache = *caches.at(a.proxy);
    StrokeEmbedderOptions o;
    o.lengthScaleWorld = 0.5 * exact.meshDistance().bounds().extent().maxCoeff();
    const StrokeEmbedder embedder(cache, o);
    const Camera& camera = script.findCamera(a.camera)->camera;
    ScreenStroke screen{a.sPixels, a.pressure, a.brush.widthPixels};
    StrokeEmbedding e = embedder.embed(camera, screen, a.tool);
    for (EmbeddedStroke& piece : e.pieces) crossCheckAndPolish(cache, embedder, camera, piece);
  };

  // Time to the first stroke, lazily: the caches are created empty and the first stroke
  // fills what it needs; repeated on fresh caches.
  const int reps = options.quick ? 2 : 5;
  const auto freshCaches = [&] {
    caches.clear();
    for (const ScriptProxy& p : script.proxies) {
      auto c = std::make_unique<FieldCache>(*scene.find(p.name)->field);
      c->setActiveLevels({levels[p.name].begin(), levels[p.name].end()});
      caches.emplace(p.name, std::move(c));
    }
  };
  std::vector<double> lazyFirst;
  for (int r = 0; r < reps; ++r) {
    const double t0 = nowSeconds();
    freshCaches();
    embedAction(0);
    lazyFirst.push_back(nowSeconds() - t0);
  }
  const RepeatStats lazyFirstStats = statsOf(lazyFirst);
  const double lazyFirstSeconds = lazyFirstStats.median;
  // The same stroke on the now warm cache: what an eager grid would serve it at.
  const double warmFirstSeconds = repeatSeconds(0, reps, [&] { embedAction(0); }).median;
  const double sessionStart = nowSeconds();
  for (std::size_t i = 1; i < actions; ++i) embedAction(i);
  const double sessionSeconds = nowSeconds() - sessionStart;

  // Eager: each proxy's band built at once over the same levels: from the lowest active
  // level minus the band (and the trilinear reach) to the highest plus it.
  std::size_t lazyBytes = 0, eagerBytes = 0, lazyLeaves = 0, eagerLeaves = 0;
  double eagerSeconds = 0.0, eagerFirstProxySeconds = 0.0;
  const std::string firstProxy = script.actions[0].proxy;
  for (const ScriptProxy& p : script.proxies) {
    const FieldCache& c = *caches.at(p.name);
    const FieldCacheStats st = c.stats();
    lazyBytes += st.bytes;
    lazyLeaves += st.leavesResident;
    const double h = c.voxelSize(), reach = c.bandHalfWidthVoxels() + std::sqrt(3.0);
    const double lo = *levels[p.name].begin(), hi = *levels[p.name].rbegin();
    const EagerNarrowBand eager = buildEagerNarrowBand(scene.find(p.name)->field->meshDistance().mesh(), h,
                                                       c.voxelOriginWorld(), std::max(0.0, hi) / h + reach,
                                                       std::max(0.0, -lo) / h + reach);
    eagerBytes += eager.bytes;
    eagerLeaves += eager.leaves;
    eagerSeconds += eager.buildSeconds;
    if (p.name == firstProxy) {
      std::vector<double> builds = {eager.buildSeconds};
      for (int r = 1; r < reps; ++r)
        builds.push_back(buildEagerNarrowBand(scene.find(p.name)->field->meshDistance().mesh(), h, c.voxelOriginWorld(),
                                              std::max(0.0, hi) / h + reach, std::max(0.0, -lo) / h + reach)
                             .buildSeconds);
      eagerFirstProxySeconds = statsOf(builds).median;
    }
  }

  BenchResults out;
  BenchResult bytes = plainResult("cache.lazy_vs_eager", static_cast<double>(lazyBytes), "bytes");
  bytes.peer = "OpenVDB meshToSignedDistanceField over the same bands";
  bytes.peerValue = static_cast<double>(eagerBytes);
  bytes.threads = tbb::info::default_concurrency();
  bytes.extra = {{"session", "data/demos/tree/input.json"}, {"actions", actions},
                 {"proxies", script.proxies.size()},        {"lazy_leaves", lazyLeaves},
                 {"eager_leaves", eagerLeaves},             {"eager_build_s", eagerSeconds},
                 {"session_s", sessionSeconds}};
  out.push_back(bytes);
  BenchResult first = timedResult("cache.lazy_vs_eager.first_stroke", lazyFirstStats, "s", 1);
  first.peer = "eager: build the first proxy's band, then embed the stroke (warm time)";
  first.peerValue = eagerFirstProxySeconds + warmFirstSeconds;
  first.threads = tbb::info::default_concurrency();
  first.extra = {{"eager_build_s", eagerFirstProxySeconds}, {"warm_stroke_s", warmFirstSeconds},
                 {"sooner", first.peerValue / lazyFirstSeconds}};
  out.push_back(first);
  return out;
}

BenchResults cacheSculptUpdateCase(const BenchOptions& options) {
  // The session's proxy under 1,000 of its sculpts (100 with --quick), its band filled
  // around the strokes to time; then strokes of R = 16 voxels, each added to the field and
  // brought into the cache by the next query (the cache's own update: the field's index
  // update is outside the timing), then undone; three times, and then added for good.
  const std::size_t background = options.quick ? 100 : 1000, timed = options.quick ? 8 : 40;
  const TriangleMesh mesh = sessionProxyMesh();
  ProxyField field(mesh);
  const double diagonal = mesh.bounds().diagonal();
  addSurfaceSculpts(field, mesh, background, 0.02 * diagonal, 0.06 * diagonal, 2011);
  FieldCache cache(field);
  const double h = cache.voxelSize(), radius = 16.0 * h;
  cache.setActiveLevels({0.0, 0.03 * diagonal});

  // The strokes to time, made on a copy of the field so the cache sees none of them yet.
  ProxyField probe(mesh);
  for (const SculptStroke& s : field.sculpts()) probe.addSculpt(s);
  const std::vector<SculptStroke> strokes = addSurfaceSculpts(probe, mesh, timed, radius, radius, 16);
  std::vector<Vec3> seeds;
  for (const SculptStroke& s : strokes) seeds.insert(seeds.end(), s.pointsWorld.begin(), s.pointsWorld.end());
  const std::size_t leafCap = options.quick ? 1500 : 12000;
  const double fillStart = nowSeconds();
  // Filled until leafCap leaves are resident: a bound on the case's time.
  struct LeafCap : Interrupter {
    const FieldCache* cache = nullptr;
    std::size_t cap = 0;
    bool wasInterrupted(int) override { return cache->stats().leavesResident >= cap; }
  } stopAtCap;
  stopAtCap.cache = &cache;
  stopAtCap.cap = leafCap;
  try {
    cache.fillBands(seeds, &stopAtCap);
  } catch (const InterruptedError&) {
  }
  const std::size_t leaves = cache.stats().leavesResident;
  const double fillSeconds = nowSeconds() - fillStart;

  // Each stroke added and undone three times, its fastest of each kept: the VM's noise
  // doubles single timings.
  std::vector<double> addMs, undoMs, voxels, syncMs;
  std::vector<double> overlap;
  for (const SculptStroke& s : strokes) {
    const Vec3 query = s.pointsWorld.front();
    double add = 1e300, undo = 1e300, sync = 1e300;
    for (int attempt = 0; attempt < 3; ++attempt) {
      field.addSculpt(s);
      const FieldCacheStats before = cache.stats();
      double t0 = nowSeconds();
      cache.sample(query);
      add = std::min(add, (nowSeconds() - t0) * 1e3);
      const FieldCacheStats after = cache.stats();
      sync = std::min(sync, (after.sculptUpdateSeconds - before.sculptUpdateSeconds) * 1e3);
      if (attempt == 0) voxels.push_back(double(after.sculptVoxelsUpdated - before.sculptVoxelsUpdated));
      field.removeLastSculpt();
      t0 = nowSeconds();
      cache.sample(query);
      undo = std::min(undo, (nowSeconds() - t0) * 1e3);
    }
    field.addSculpt(s);
    cache.sample(query);
    overlap.push_back(static_cast<double>(field.sculptIndex().evaluate(query, field.sculpts()).contributing));
    addMs.push_back(add);
    undoMs.push_back(undo);
    syncMs.push_back(sync);
  }
  const auto summary = [](const std::vector<double>& v) {
    return nlohmann::json{{"median", percentile(v, 0.5)}, {"p90", percentile(v, 0.9)},
                          {"max", *std::max_element(v.begin(), v.end())}};
  };
  BenchResults out;
  BenchResult r = timedResult("cache.sculpt_update", statsOf(addMs), "ms/stroke", tbb::info::default_concurrency());
  r.extra = {{"radius_voxels", radius / h},
             {"strokes", timed},
             {"background_sculpts", background},
             {"kernels_at_first_point", summary(overlap)},
             {"voxels_updated", summary(voxels)},
             {"add_ms", summary(addMs)},
             {"add_sync_ms", summary(syncMs)},
             {"undo_ms", summary(undoMs)},
             {"band_leaves_filled", leaves},
             {"band_fill_s", fillSeconds},
             {"goal_ms", 2.0}};
  out.push_back(r);
  BenchResult u = timedResult("cache.sculpt_update.undo", statsOf(undoMs), "ms/stroke", tbb::info::default_concurrency());
  out.push_back(u);
  return out;
}

}  // namespace overcoat::bench
