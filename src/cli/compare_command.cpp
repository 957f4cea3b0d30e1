// `overcoat compare MESH_OR_PAINTING [--proxy NAME] [--voxel H] [--band W] [--level L]
// [--samples N] [--seed S] [--json]`: the sparse cache against the exact field in the band
// around level L (error, sign flips, speed), and its memory and fill time against the same
// band built eagerly by OpenVDB.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cache/band_points.h"
#include "cache/eager_narrow_band.h"
#include "cache/field_cache.h"
#include "cli/canvas_source.h"
#include "cli/cli_command.h"
#include "util/progress_bar.h"
#include "util/error.h"

namespace overcoat::cli {
namespace {

struct CompareOptions {
  std::string source;
  std::string proxy;
  double voxel = 0.0;  // world units; 0: the cache's default
  double band = 3.0;   // voxels
  double level = 0.0;  // field units
  long long samples = 10000;
  std::uint64_t seed = 1;
  bool json = false;
  bool quiet = false;
};

constexpr double kMaxEagerLevelVoxels = 32.0;  // keeps the eager comparison within memory


void validate(const CompareOptions& o, bool voxelGiven) {
  if (voxelGiven && !(o.voxel > 0.0 && std::isfinite(o.voxel)))
    throw ArgumentError("--voxel", "must be a positive number of world units, got " + flagNumber(o.voxel));
  if (!(o.band > 0.0 && o.band <= 64.0))
    throw ArgumentError("--band", "must be a number of voxels in (0, 64], got " + flagNumber(o.band));
  if (!std::isfinite(o.level)) throw ArgumentError("--level", "must be a finite number");
  if (o.samples < 1 || o.samples > 10'000'000)
    throw ArgumentError("--samples", "must be between 1 and 10,000,000, got " + std::to_string(o.samples));
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Median over three passes of `pass` (which runs once over all points), seconds per pass.
template <typename Pass>
double medianPassSeconds(Pass&& pass) {
  double t[3];
  for (double& s : t) {
    const auto start = std::chrono::steady_clock::now();
    pass();
    s = seconds(start);
  }
  std::sort(t, t + 3);
  return t[1];
}

struct Percentiles {
  double p50 = 0.0, p99 = 0.0, max = 0.0;
};
Percentiles percentiles(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return {};
  return {v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 99 / 100)], v.back()};
}

int runCompare(const CompareOptions& o, bool voxelGiven) {
  validate(o, voxelGiven);
  const std::unique_ptr<CanvasSource> source = loadCanvasSource(o.source, o.proxy);
  const ProxyField& field = *source->proxy->field;
  if (voxelGiven) checkVoxelsAcross(field, o.voxel);
  FieldCacheOptions options;
  options.voxelSize = voxelGiven ? o.voxel : 0.0;
  options.bandHalfWidthVoxels = o.band;
  FieldCache cache(field, options);
  cache.setActiveLevels({o.level});
  const double h = cache.voxelSize();
  BandPoints band;
  try {
    band = sampleBandPoints(field, o.level, o.band * h, static_cast<std::size_t>(o.samples), o.seed);
  } catch (const ArgumentError& e) {
    throw ArgumentError("--level " + flagNumber(o.level) + ", --samples " + std::to_string(o.samples), e.problem());
  }
  const std::vector<Vec3>& points = band.pointsWorld;
  const double n = static_cast<double>(points.size());

  // Six phases, each a step of the bar: cold fill, exact, cached, batch, errors, eager.
  ProgressBar bar("comparing", 6, o.quiet);
  // Lazy: a cold batch fills what the points need; then warm single samples and batches.
  std::vector<FieldSample> cached;
  const auto coldStart = std::chrono::steady_clock::now();
  cache.sampleBatch(points, cached);
  const double coldSeconds = seconds(coldStart);
  const FieldCacheStats filled = cache.stats();
  bar.update(1);
  double sink = 0.0;  // keeps the timed loops from being optimized away
  const double exactSeconds = medianPassSeconds([&] {
    for (const Vec3& p : points) sink += field.sample(p).value;
  });
  bar.update(2);
  const double cachedSeconds = medianPassSeconds([&] {
    for (const Vec3& p : points) sink += cache.sample(p).value;
  });
  bar.update(3);
  std::vector<FieldSample> batch;
  const double batchSeconds = medianPassSeconds([&] { cache.sampleBatch(points, batch); });
  bar.update(4);

  std::vector<double> error(points.size());
  std::size_t flips = 0, flipsBeyond = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double e = band.samples[i].value - o.level, c = cached[i].value - o.level;
    error[i] = std::abs(c - e) / h;
    if ((c < 0.0) != (e < 0.0)) {
      ++flips;
      if (std::abs(e) > cache.toleranceVoxels() * h) ++flipsBeyond;
    }
  }
  const Percentiles err = percentiles(error);
  bar.update(5);

  // Eager: the mesh's SDF band wide enough to interpolate anywhere within the level's band.
  // meshToSignedDistanceField grows bands from the surface only, so a level far from it
  // would need the whole shell in between: skipped past kMaxEagerLevelVoxels.
  const double reach = o.band + std::sqrt(3.0);
  const double exterior = std::max(0.0, o.level / h) + reach, interior = std::max(0.0, -o.level / h) + reach;
  const bool eagerBuilt = std::abs(o.level) / h <= kMaxEagerLevelVoxels;
  EagerNarrowBand eager;
  Percentiles eagerErr;
  if (eagerBuilt) {
    eager = buildEagerNarrowBand(field.meshDistance().mesh(), h, cache.voxelOriginWorld(), exterior, interior, points);
    std::vector<double> eagerError(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      eagerError[i] = std::abs(eager.probeValues[i] - band.samples[i].value) / h;
    eagerErr = percentiles(eagerError);
  }

  bar.update(6);
  bar.finish();
  const FieldCacheStats s = cache.stats();
  const double exactUs = exactSeconds / n * 1e6, cachedUs = cachedSeconds / n * 1e6, batchUs = batchSeconds / n * 1e6;
  const double featureShare = double(filled.featureFallbacks) / n;
  if (o.json) {
    nlohmann::json j = {
        {"source", o.source},
        {"proxy", source->proxy->name},
        {"sculpts", field.sculpts().size()},
        {"voxel_size", h},
        {"band_voxels", o.band},
        {"level", o.level},
        {"samples", points.size()},
        {"seed", o.seed},
        {"tolerance_voxels", cache.toleranceVoxels()},
        {"error_voxels", {{"p50", err.p50}, {"p99", err.p99}, {"max", err.max}}},
        {"sign_flips", flips},
        {"sign_flips_beyond_tolerance", flipsBeyond},
        {"exact_us", exactUs},
        {"cached_us", cachedUs},
        {"speedup", exactUs / cachedUs},
        {"cached_batch_us", batchUs},
        {"feature_fallback_share", featureShare},
        {"lazy_bytes", s.bytes},
        {"lazy_leaves", s.leavesResident},
        {"lazy_fill_s", filled.fillSeconds},
        {"lazy_cold_batch_s", coldSeconds},
        {"eager_matches_field", field.sculpts().empty()},  // meshToSignedDistanceField knows no sculpts
    };
    if (eagerBuilt) {
      j["eager_bytes"] = eager.bytes;
      j["eager_leaves"] = eager.leaves;
      j["eager_build_s"] = eager.buildSeconds;
      j["eager_band_voxels"] = {{"exterior", exterior}, {"interior", interior}};
      j["eager_error_voxels"] = {{"p50", eagerErr.p50}, {"p99", eagerErr.p99}, {"max", eagerErr.max}};
    } else {  // null: not built (see eager_skipped)
      for (const char* key : {"eager_bytes", "eager_leaves", "eager_build_s"}) j[key] = nullptr;
      j["eager_skipped"] = "level more than " + flagNumber(kMaxEagerLevelVoxels) + " voxels from the surface";
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("compare %s (proxy '%s'): level %g, band %g voxels, voxel %g, %zu samples (seed %llu)\n",
                o.source.c_str(), source->proxy->name.c_str(), o.level, o.band, h, points.size(),
                static_cast<unsigned long long>(o.seed));
    std::printf("  error (voxels)   p50 %.3g  p99 %.3g  max %.3g  (tolerance %g)\n", err.p50, err.p99, err.max,
                cache.toleranceVoxels());
    std::printf("  sign flips       %zu (%zu where |f - level| > tolerance)\n", flips, flipsBeyond);
    std::printf("  exact            %.3f us/sample (one thread, random order)\n", exactUs);
    std::printf("  cached, warm     %.3f us/sample (%.1fx); batch of all %.3f us/sample\n", cachedUs,
                exactUs / cachedUs, batchUs);
    std::printf("  lazy cache       %llu leaves, %.2f MB, filled in %.3f s; %.1f%% of samples exact at features\n",
                static_cast<unsigned long long>(s.leavesResident), s.bytes / 1e6, filled.fillSeconds,
                100.0 * featureShare);
    if (eagerBuilt)
      std::printf("  eager band       %zu leaves, %.2f MB, built in %.3f s (meshToSignedDistanceField, %.2f voxels out,"
                  " %.2f in); error p99 %.3g max %.3g voxels%s\n",
                  eager.leaves, eager.bytes / 1e6, eager.buildSeconds, exterior, interior, eagerErr.p99, eagerErr.max,
                  field.sculpts().empty() ? "" : " (proxy mesh only: no sculpts)");
    else
      std::printf("  eager band       not built: level %g is more than %g voxels from the surface, and OpenVDB grows"
                  " bands from the surface\n", o.level, kMaxEagerLevelVoxels);
  }
  const volatile double keep = sink;  // the timed loops must not be optimized away
  (void)keep;
  return 0;
}

}  // namespace

CommandRegistration registerCompareCommand(CLI::App& parent) {
  auto opt = std::make_shared<CompareOptions>();
  CLI::App* app = parent.add_subcommand(
      "compare", "Compare the sparse cache with the exact field in a band (error, speed, memory vs eager OpenVDB)");
  app->add_option("MESH_OR_PAINTING", opt->source, "Proxy mesh file (paintings: not yet)")->required();
  app->add_option("--proxy", opt->proxy, "Proxy to compare (default: the only one)");
  CLI::Option* voxel = app->add_option("--voxel", opt->voxel, "Voxel size, world units (default: bbox diagonal / 256)");
  app->add_option("--band", opt->band, "Band half-width around the level, voxels (default 3)");
  app->add_option("--level", opt->level, "Level whose band is sampled, field units (default 0)");
  app->add_option("--samples", opt->samples, "Number of random points in the band (default 10000)");
  app->add_option("--seed", opt->seed, "Random seed (default 1)");
  app->add_flag("--json", opt->json, "Print one JSON object");
  addQuietFlag(*app, opt->quiet);
  return {app, [opt, voxel]() { return runCompare(*opt, voxel->count() > 0); }};
}

}  // namespace overcoat::cli
