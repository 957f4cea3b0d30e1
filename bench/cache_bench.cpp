// cache_bench: the sparse cache (issue 3) against the exact field and against OpenVDB's
// eager narrow band, on a ~100k-triangle procedural bumpy sphere and the 1280-triangle test
// sphere. Prints figures; asserts nothing. docs/cache.md records a run.
//
//   cache_bench [--quick]     (--quick: fewer samples and strokes, for a smoke run)

#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <thread>

#include "cache/band_points.h"
#include "cache/eager_narrow_band.h"
#include "cache/field_cache.h"
#include "field/sphere_trace.h"
#include "mesh/mesh_import.h"
#include "mesh/mesh_validation.h"

using namespace overcoat;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::string firstLine(const char* path, const char* prefix) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

// A closed cube-sphere of 12 m^2 triangles with smooth radial bumps (m = 91: 99,372).
TriangleMesh bumpySphere(int m) {
  TriangleMesh mesh;
  std::map<std::array<int, 3>, std::uint32_t> index;  // integer cube-surface lattice -> vertex
  const auto vertex = [&](std::array<int, 3> q) {
    const auto it = index.find(q);
    if (it != index.end()) return it->second;
    const Vec3 d = Vec3(q[0], q[1], q[2]).normalized();
    const double r = 1.0 + 0.05 * std::sin(5 * d.x() + 1.0) * std::sin(4 * d.y()) * std::sin(6 * d.z() + 0.5) +
                     0.02 * std::sin(13 * d.x()) * std::sin(11 * d.z());
    mesh.vertices.push_back(r * d);
    const auto id = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
    index.emplace(q, id);
    return id;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {-m, m}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int i = -m; i < m; i += 2)
        for (int j = -m; j < m; j += 2) {
          std::array<int, 3> q[4];
          const int du[4] = {0, 2, 2, 0}, dv[4] = {0, 0, 2, 2};
          for (int k = 0; k < 4; ++k) {
            q[k][axis] = side;
            q[k][u] = i + du[k];
            q[k][v] = j + dv[k];
          }
          std::uint32_t id[4];
          for (int k = 0; k < 4; ++k) id[k] = vertex(q[k]);
          // (u, v) turns counter-clockwise seen from +axis: the -axis face winds the other way.
          if (side > 0) {
            mesh.triangles.push_back({id[0], id[1], id[2]});
            mesh.triangles.push_back({id[0], id[2], id[3]});
          } else {
            mesh.triangles.push_back({id[0], id[2], id[1]});
            mesh.triangles.push_back({id[0], id[3], id[2]});
          }
        }
    }
  return mesh;
}

struct Percentiles {
  double p50, p99, max;
};
Percentiles percentiles(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v[v.size() * 99 / 100], v.back()};
}

// One painted stroke's field queries, as the embedder makes them: per point a sphere trace
// from the camera, then optimizer-like iterations converging along the ray.
struct Stroke {
  Vec3 cameraWorld;
  std::vector<Vec3> targetsWorld;  // on the surface
};

Stroke makeStroke(const ProxyField& field, std::mt19937_64& rng, int points, double spacing) {
  const TriangleMesh& mesh = field.meshDistance().mesh();
  const auto& t = mesh.triangles[rng() % mesh.triangles.size()];
  Vec3 p = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
  const Vec3 n = field.sample(p).gradient.normalized();
  std::normal_distribution<double> g(0.0, 1.0);
  Vec3 dir = Vec3(g(rng), g(rng), g(rng));
  dir = (dir - dir.dot(n) * n).normalized();
  Stroke s;
  s.cameraWorld = p + 2.5 * field.bounds().diagonal() * n;
  for (int i = 0; i < points; ++i) {
    s.targetsWorld.push_back(p);
    p += spacing * dir;
    for (int k = 0; k < 3; ++k) {  // back onto the surface
      const FieldSample f = field.sample(p);
      p -= f.value * f.gradient / std::max(f.gradient.squaredNorm(), 1e-12);
    }
  }
  return s;
}

// Runs a stroke's queries on `field`; returns a checksum.
double runStroke(const CanvasField& field, const Stroke& s, double h) {
  double sum = 0.0;
  for (const Vec3& target : s.targetsWorld) {
    const Vec3 d = (target - s.cameraWorld).normalized();
    const SphereTraceResult r = sphereTrace(field, s.cameraWorld, d, 0.0);
    const double t0 = r.hit() ? r.t : (target - s.cameraWorld).norm();
    FieldQueryHint hint;
    for (int it = 0; it < 40; ++it) {  // depth iterations closing in on the level
      const double offset = 2.0 * h * std::pow(0.85, it) * ((it & 1) ? 1.0 : -1.0);
      sum += field.sample(s.cameraWorld + (t0 + offset) * d, &hint).value;
    }
  }
  return sum;
}

void benchMesh(const std::string& label, TriangleMesh mesh, std::size_t samples, int sessionStrokes) {
  const MeshReport report = prepareProxyMesh(mesh);
  if (!report.closed || !report.oriented || !report.outward)
    std::printf("warning: %s is not a closed, outward mesh: its signed distance is wrong\n", label.c_str());
  const auto t0 = now();
  ProxyField field(mesh);
  std::printf("\n== %s: %zu triangles (field build %.2f s)\n", label.c_str(), mesh.triangles.size(), now() - t0);
  FieldCache cache(field);
  const double h = cache.voxelSize();
  std::printf("voxel %.5g (diagonal / 256), band %.0f voxels, tolerance %.2f voxel\n", h, cache.bandHalfWidthVoxels(),
              cache.toleranceVoxels());
  const BandPoints band = sampleBandPoints(field, 0.0, 3.0 * h, samples, 7);
  const std::vector<Vec3>& pts = band.pointsWorld;
  const double n = double(pts.size());

  // Accuracy and speed, random points in the band.
  for (const bool guard : {true, false}) {
    FieldCacheOptions o;
    o.exactAtFeatures = guard;
    FieldCache c(field, o);
    std::vector<FieldSample> out;
    const double tFill = now();
    c.sampleBatch(pts, out);
    const double coldSeconds = now() - tFill;
    std::vector<double> err(pts.size());
    std::size_t flips = 0, flipsBeyond = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      err[i] = std::abs(out[i].value - band.samples[i].value) / h;
      if ((out[i].value < 0) != (band.samples[i].value < 0)) {
        ++flips;
        if (std::abs(band.samples[i].value) > 0.05 * h) ++flipsBeyond;
      }
    }
    const Percentiles e = percentiles(err);
    const FieldCacheStats st = c.stats();
    std::printf("[%s] error voxels p50 %.2g p99 %.3g max %.3g; sign flips %zu of %zu (%zu beyond tolerance); "
                "%.1f%% of samples exact at features; cold batch %.2f s\n",
                guard ? "trilinear + exact at features" : "trilinear only", e.p50, e.p99, e.max, flips, pts.size(),
                flipsBeyond, 100.0 * st.featureFallbacks / n, coldSeconds);
  }

  std::vector<FieldSample> out;
  cache.sampleBatch(pts, out);  // warm
  const FieldCacheStats afterPoints = cache.stats();
  double sink = 0.0;
  const auto perSample = [&](auto&& pass, int reps) {
    std::vector<double> t;
    for (int r = 0; r < reps; ++r) {
      const double s = now();
      pass();
      t.push_back((now() - s) / n * 1e6);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
  };
  const double exactRandom = perSample([&] { for (const Vec3& p : pts) sink += field.sample(p).value; }, 3);
  const double cachedRandom = perSample([&] { for (const Vec3& p : pts) sink += cache.sample(p).value; }, 5);
  const double batchRandom = perSample([&] { cache.sampleBatch(pts, out); }, 5);
  // Coherent: each point then nine neighbours within half a voxel (an optimizer's iterations).
  std::vector<Vec3> coherent;
  for (std::size_t i = 0; i < std::min<std::size_t>(pts.size(), 4000); ++i)
    for (int k = 0; k < 10; ++k)
      coherent.push_back(pts[i] + 0.5 * h * Vec3(std::sin(1.3 * k + i), std::cos(0.7 * k + i), std::sin(2.1 * k)));
  cache.sampleBatch(coherent, out);
  const double nc = double(coherent.size());
  const auto perCoherent = [&](auto&& pass, int reps) {
    std::vector<double> t;
    for (int r = 0; r < reps; ++r) {
      const double s = now();
      pass();
      t.push_back((now() - s) / nc * 1e6);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
  };
  FieldQueryHint hint;
  const double exactCoherent = perCoherent([&] { for (const Vec3& p : coherent) sink += field.sample(p, &hint).value; }, 3);
  const double cachedCoherent = perCoherent([&] { for (const Vec3& p : coherent) sink += cache.sample(p).value; }, 5);
  const double batchCoherent = perCoherent([&] { cache.sampleBatch(coherent, out); }, 5);
  // Two threads calling sample() on one cache.
  double twoThreads = 0.0;
  {
    const double s = now();
    std::vector<std::thread> th;
    std::vector<double> acc(2, 0.0);
    for (int t = 0; t < 2; ++t)
      th.emplace_back([&, t] {
        for (int r = 0; r < 3; ++r)
          for (const Vec3& p : coherent) acc[t] += cache.sample(p).value;
      });
    for (auto& x : th) x.join();
    twoThreads = (now() - s) / (3 * nc) * 1e6;
    sink += acc[0] + acc[1];
  }
  std::printf("per sample, random order: exact %.3f us, cached %.3f us (%.1fx), cached batch %.3f us (%.1fx)\n",
              exactRandom, cachedRandom, exactRandom / cachedRandom, batchRandom, exactRandom / batchRandom);
  std::printf("per sample, coherent:     exact %.3f us (hinted), cached %.3f us (%.1fx), cached batch %.3f us "
              "(%.1fx), 2 threads x sample() %.3f us per sample per thread\n",
              exactCoherent, cachedCoherent, exactCoherent / cachedCoherent, batchCoherent,
              exactCoherent / batchCoherent, twoThreads);

  // Memory and fill time: the lazy cache after the random points, the whole lazy band, and
  // the eager band (wide enough to interpolate anywhere in the 3-voxel band).
  const double reach = 3.0 + std::sqrt(3.0);
  const EagerNarrowBand eager = buildEagerNarrowBand(field.meshDistance().mesh(), h, cache.voxelOriginWorld(), reach, reach);
  FieldCacheOptions plain;
  plain.exactAtFeatures = false;
  FieldCache full(field, plain), fullGuard(field);
  const double tFull = now();
  full.fillBands(field.meshDistance().mesh().vertices);
  const double fullSeconds = now() - tFull;
  const double tFullGuard = now();
  fullGuard.fillBands(field.meshDistance().mesh().vertices);
  const double fullGuardSeconds = now() - tFullGuard;
  std::printf("eager meshToSignedDistanceField band (%.2f voxels each side): %zu leaves, %.2f MB, built in %.3f s\n",
              reach, eager.leaves, eager.bytes / 1e6, eager.buildSeconds);
  std::printf("lazy, after %zu random band points: %llu leaves, %.2f MB, fill %.3f s\n", pts.size(),
              static_cast<unsigned long long>(afterPoints.leavesResident), afterPoints.bytes / 1e6,
              afterPoints.fillSeconds);
  std::printf("lazy, whole band by fillBands: %llu leaves, %.2f MB, %.3f s (8^3 fill); %.3f s (9^3 fill with the "
              "feature test)\n",
              static_cast<unsigned long long>(full.stats().leavesResident), full.stats().bytes / 1e6, fullSeconds,
              fullGuardSeconds);

  // Time to first stroke and a painting session, from a cold cache.
  std::mt19937_64 rng(99);
  const double spacing = 0.004 * field.bounds().diagonal();
  std::vector<Stroke> strokes;
  for (int i = 0; i < sessionStrokes; ++i) strokes.push_back(makeStroke(field, rng, 64, spacing));
  FieldCache session(field);
  const double tFirst = now();
  sink += runStroke(session, strokes[0], h);
  const double firstLazy = now() - tFirst;
  const FieldCacheStats first = session.stats();
  const double tWarm = now();
  sink += runStroke(session, strokes[0], h);
  const double warmStroke = now() - tWarm;
  const double tExact = now();
  sink += runStroke(field, strokes[0], h);
  const double exactStroke = now() - tExact;
  std::printf("session memory (lazy bytes / eager bytes) after strokes:");
  for (std::size_t i = 1; i < strokes.size(); ++i) {
    sink += runStroke(session, strokes[i], h);
    if (i + 1 == 5 || i + 1 == 10 || i + 1 == 20 || i + 1 == strokes.size())
      std::printf(" %zu: %.1f%%", i + 1, 100.0 * session.stats().bytes / eager.bytes);
  }
  std::printf("\n");
  const FieldCacheStats all = session.stats();
  std::printf("first stroke (64 points: trace + 40 iterations each), cold lazy cache: %.3f s (%llu leaves filled, "
              "%.3f s of fill); the same stroke warm %.3f s; on the exact field %.3f s\n",
              firstLazy, static_cast<unsigned long long>(first.leavesFilled), first.fillSeconds, warmStroke,
              exactStroke);
  std::printf("  eager: build %.3f s before the first query, then serve (about the warm time): first stroke %.1fx "
              "sooner lazily\n",
              eager.buildSeconds, (eager.buildSeconds + warmStroke) / firstLazy);
  std::printf("session of %d strokes: lazy %llu leaves, %.2f MB = %.1f%% of the eager band's bytes; hit rate %.3f, "
              "%llu exact fallbacks, %llu feature fallbacks, fill %.3f s\n",
              sessionStrokes, static_cast<unsigned long long>(all.leavesResident), all.bytes / 1e6,
              100.0 * all.bytes / eager.bytes, all.hitRate(), static_cast<unsigned long long>(all.exactFallbacks),
              static_cast<unsigned long long>(all.featureFallbacks), all.fillSeconds);
  if (sink == 0.123456789) std::printf(" ");  // keeps the timed loops from being optimized away
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::printf("cache_bench: %s; %u hardware threads; load average at start %s\n",
              firstLine("/proc/cpuinfo", "model name").c_str(), std::thread::hardware_concurrency(),
              loadAverage().c_str());
  const std::size_t samples = quick ? 3000 : 20000;
  const int strokes = quick ? 5 : 40;
  benchMesh("bumpy sphere", bumpySphere(quick ? 30 : 91), samples, strokes);
  benchMesh("data/meshes/sphere.obj", importMesh(std::string(OVERCOAT_DATA_DIR) + "/meshes/sphere.obj"), samples,
            strokes);
  std::printf("\nload average at end %s\n", loadAverage().c_str());
  return 0;
}
