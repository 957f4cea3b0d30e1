#include "cli/field_comparison.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cache/band_points.h"
#include "cache/eager_narrow_band.h"
#include "cache/field_cache.h"
#include "cli/canvas_source.h"
#include "util/error.h"

namespace overcoat::cli {
namespace {

constexpr double kMaxEagerLevelVoxels = 32.0;  // keeps the eager comparison within memory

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
nlohmann::json toJson(const Percentiles& p) { return {{"p50", p.p50}, {"p99", p.p99}, {"max", p.max}}; }

}  // namespace

void checkFieldComparisonOptions(const FieldComparisonOptions& o, bool voxelGiven) {
  if (voxelGiven && !(o.voxelWorld > 0.0 && std::isfinite(o.voxelWorld)))
    throw ArgumentError("--voxel", "must be a positive number of world units, got " + flagNumber(o.voxelWorld));
  if (!(o.bandVoxels > 0.0 && o.bandVoxels <= 64.0))
    throw ArgumentError("--band", "must be a number of voxels in (0, 64], got " + flagNumber(o.bandVoxels));
  if (!std::isfinite(o.level)) throw ArgumentError("--level", "must be a finite number");
  if (o.samples < 1 || o.samples > 10'000'000)
    throw ArgumentError("--samples", "must be between 1 and 10,000,000, got " + std::to_string(o.samples));
}

nlohmann::json compareFields(const ProxyField& field, const std::string& source, const std::string& proxyName,
                             const FieldComparisonOptions& o, bool voxelGiven, const std::function<void(int)>& onPhase) {
  checkFieldComparisonOptions(o, voxelGiven);
  if (voxelGiven) checkVoxelsAcross(field, o.voxelWorld);
  const auto phase = [&](int k) {
    if (onPhase) onPhase(k);
  };
  FieldCacheOptions options;
  options.voxelSize = voxelGiven ? o.voxelWorld : 0.0;
  options.bandHalfWidthVoxels = o.bandVoxels;
  FieldCache cache(field, options);
  cache.setActiveLevels({o.level});
  const double h = cache.voxelSize();
  BandPoints band;
  try {
    band = sampleBandPoints(field, o.level, o.bandVoxels * h, static_cast<std::size_t>(o.samples), o.seed);
  } catch (const ArgumentError& e) {
    throw ArgumentError("--level " + flagNumber(o.level) + ", --samples " + std::to_string(o.samples), e.problem());
  }
  const std::vector<Vec3>& points = band.pointsWorld;
  const double n = static_cast<double>(points.size());

  // Lazy: a cold batch fills what the points need; then warm single samples and batches.
  std::vector<FieldSample> cached;
  const auto coldStart = std::chrono::steady_clock::now();
  cache.sampleBatch(points, cached);
  const double coldSeconds = seconds(coldStart);
  const FieldCacheStats filled = cache.stats();
  phase(1);
  double sink = 0.0;  // keeps the timed loops from being optimized away
  const double exactSeconds = medianPassSeconds([&] {
    for (const Vec3& p : points) sink += field.sample(p).value;
  });
  phase(2);
  const double cachedSeconds = medianPassSeconds([&] {
    for (const Vec3& p : points) sink += cache.sample(p).value;
  });
  phase(3);
  std::vector<FieldSample> batch;
  const double batchSeconds = medianPassSeconds([&] { cache.sampleBatch(points, batch); });
  phase(4);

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
  phase(5);

  // Eager: the mesh's SDF band wide enough to interpolate anywhere within the level's band.
  // meshToSignedDistanceField grows bands from the surface only, so a level far from it
  // would need the whole shell in between: skipped past kMaxEagerLevelVoxels.
  const double reach = o.bandVoxels + std::sqrt(3.0);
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
  phase(6);

  const FieldCacheStats s = cache.stats();
  const double exactUs = exactSeconds / n * 1e6, cachedUs = cachedSeconds / n * 1e6, batchUs = batchSeconds / n * 1e6;
  nlohmann::json j = {
      {"source", source},
      {"proxy", proxyName},
      {"sculpts", field.sculpts().size()},
      {"voxel_size", h},
      {"band_voxels", o.bandVoxels},
      {"level", o.level},
      {"samples", points.size()},
      {"seed", o.seed},
      {"tolerance_voxels", cache.toleranceVoxels()},
      {"error_voxels", toJson(err)},
      {"sign_flips", flips},
      {"sign_flips_beyond_tolerance", flipsBeyond},
      {"exact_us", exactUs},
      {"cached_us", cachedUs},
      {"speedup", exactUs / cachedUs},
      {"cached_batch_us", batchUs},
      {"feature_fallback_share", double(filled.featureFallbacks) / n},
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
    j["eager_error_voxels"] = toJson(eagerErr);
  } else {  // null: not built (see eager_skipped)
    for (const char* key : {"eager_bytes", "eager_leaves", "eager_build_s"}) j[key] = nullptr;
    j["eager_skipped"] = "level more than " + flagNumber(kMaxEagerLevelVoxels) + " voxels from the surface";
  }
  const volatile double keep = sink;  // the timed loops must not be optimized away
  (void)keep;
  return j;
}

}  // namespace overcoat::cli
