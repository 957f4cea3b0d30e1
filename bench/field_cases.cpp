#include "field_cases.h"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <string>

#include "bench_meshes.h"
#include "cgal_peer.h"
#include "field/proxy_field.h"
#include "mesh/mesh_import.h"
#include "mesh/mesh_validation.h"

namespace overcoat::bench {
namespace {

// Microseconds per query over `points`, one warm-up pass then `reps` timed passes, on the
// calling thread only (parallel = false) or on every TBB thread.
template <typename Query>
RepeatStats microsPerQuery(const std::vector<Vec3>& points, int reps, bool parallel, Query&& query) {
  std::atomic<double> sink{0.0};  // keeps the compiler from dropping the queries
  const RepeatStats s = repeatSeconds(1, reps, [&] {
    if (parallel) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 256), [&](const auto& r) {
        double local = 0.0;
        for (std::size_t i = r.begin(); i != r.end(); ++i) local += query(points[i]);
        sink.fetch_add(local, std::memory_order_relaxed);
      });
    } else {
      double local = 0.0;
      for (const Vec3& p : points) local += query(p);
      sink.fetch_add(local, std::memory_order_relaxed);
    }
  });
  return s.scaled(1e6 / static_cast<double>(points.size()));
}

TriangleMesh paperScaleTorus() {
  TriangleMesh mesh = bumpyTorus(320, 160);
  prepareProxyMesh(mesh);
  return mesh;
}

}  // namespace

BenchResults fieldExactQueryCase(const BenchOptions& options) {
  const std::size_t count = options.quick ? 4000 : 50000;
  const int reps = options.quick ? 3 : 5;
  const TriangleMesh mesh = paperScaleTorus();
  const double buildStart = nowSeconds();
  const ProxyField field(mesh);
  const double buildSeconds = nowSeconds() - buildStart;
  const MeshDistance& distance = field.meshDistance();
  const double diag = distance.bounds().diagonal();
  const std::vector<Vec3> uniform = uniformPoints(distance.bounds().scaled(1.5), count, 1);
  const std::vector<Vec3> near = nearSurfacePoints(mesh, 0.02 * diag, count, 2);
  const double cgalStart = nowSeconds();
  const CgalClosestPoint cgal(mesh);
  const double cgalBuildSeconds = nowSeconds() - cgalStart;

  const auto ours = [&](const Vec3& p) { return distance.query(p).signedDistance; };
  const auto peer = [&](const Vec3& p) { return cgal.distance(p); };
  BenchResults out;
  const nlohmann::json meshInfo = {{"mesh", "bumpy torus"}, {"triangles", mesh.triangles.size()}, {"points", count},
                                   {"bvh_build_s", buildSeconds}, {"cgal_build_s", cgalBuildSeconds}};
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    for (const auto& [label, points] : {std::pair<const char*, const std::vector<Vec3>*>{"uniform", &uniform},
                                        std::pair<const char*, const std::vector<Vec3>*>{"near", &near}}) {
      const RepeatStats us = microsPerQuery(*points, reps, false, ours);
      const RepeatStats cgalUs = microsPerQuery(*points, reps, false, peer);
      const std::string name = std::string(label) == "uniform" ? "field.exact_query" : "field.exact_query.near";
      BenchResult r = timedResult(name, us, "us/query", 1);
      r.peer = "CGAL AABB_tree closest point, same points";
      r.peerValue = cgalUs.median;
      r.extra = meshInfo;
      r.extra["points_set"] = std::string(label) == "uniform" ? "uniform in 1.5x bbox" : "within 2% of the diagonal";
      r.extra["peer_min"] = cgalUs.min;
      r.extra["peer_max"] = cgalUs.max;
      r.extra["unseeded_us"] =
          microsPerQuery(*points, reps, false, [&](const Vec3& p) { return distance.queryUnseeded(p).signedDistance; })
              .median;
      out.push_back(r);
    }
  }
  {
    const int threads = tbb::info::default_concurrency();
    BenchResult r = timedResult("field.exact_query.uniform_all_threads", microsPerQuery(uniform, reps, true, ours),
                                "us/query", threads);
    r.peer = "CGAL AABB_tree, all threads";
    r.peerValue = microsPerQuery(uniform, reps, true, peer).median;
    out.push_back(r);
  }

  // Brute force (every triangle per query) on the same torus and points: a subset of the
  // uniform points, since each query tests all 102,400 triangles. Ours is timed on the same
  // subset, so the two figures are of the same queries.
  {
    const std::size_t subset = options.quick ? 40 : 400;
    const std::vector<Vec3> pts(uniform.begin(), uniform.begin() + static_cast<std::ptrdiff_t>(subset));
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const RepeatStats brute =
        microsPerQuery(pts, reps, false, [&](const Vec3& p) { return distance.queryBruteForce(p).signedDistance; });
    const RepeatStats fast = microsPerQuery(pts, reps, false, ours);
    BenchResult r = timedResult("field.exact_query.brute_force", fast, "us/query", 1);
    r.peer = "brute force over every triangle, same torus, same points";
    r.peerValue = brute.median;
    r.extra = meshInfo;
    r.extra["points"] = subset;
    r.extra["points_set"] = "the first points of the uniform set (1.5x bbox)";
    r.extra["peer_min"] = brute.min;
    r.extra["peer_max"] = brute.max;
    out.push_back(r);
  }
  // The winding-number path: the same torus with a window cut in it (every triangle whose
  // centroid lies beyond 60% of the largest x), so it is open and signed by the winding
  // number. Near points, the path's hardest set.
  {
    TriangleMesh open;
    open.vertices = mesh.vertices;
    const double cut = 0.6 * mesh.bounds().hi.x();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      if ((mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)).x() / 3.0 <= cut) open.triangles.push_back(mesh.triangles[t]);
    const MeshDistance openDistance(open);
    const CgalClosestPoint openCgal(open);
    const std::size_t openCount = options.quick ? 1000 : 10000;
    const std::vector<Vec3> pts = nearSurfacePoints(open, 0.02 * diag, openCount, 6);
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const RepeatStats us = microsPerQuery(pts, reps, false, [&](const Vec3& p) { return openDistance.query(p).signedDistance; });
    const RepeatStats cgalUs = microsPerQuery(pts, reps, false, [&](const Vec3& p) { return openCgal.distance(p); });
    BenchResult r = timedResult("field.exact_query.open_mesh", us, "us/query", 1);
    r.peer = "CGAL AABB_tree closest point (unsigned), same open mesh and points";
    r.peerValue = cgalUs.median;
    r.extra = {{"mesh", "bumpy torus with a window cut"}, {"triangles", open.triangles.size()}, {"points", pts.size()},
               {"points_set", "within 2% of the diagonal"},
               {"sign_method", signMethodName(openDistance.sign().method)},
               {"closed_torus_same_points_us",
                microsPerQuery(pts, reps, false, [&](const Vec3& p) { return distance.query(p).signedDistance; }).median},
               {"peer_min", cgalUs.min}, {"peer_max", cgalUs.max}};
    out.push_back(r);
  }
  // Both on the 1,280-triangle sphere, where brute force is cheap enough for many points.
  {
    TriangleMesh small = importMesh(std::string(OVERCOAT_DATA_DIR) + "/meshes/sphere.obj");
    prepareProxyMesh(small);
    const MeshDistance smallDistance(small);
    const std::vector<Vec3> pts = uniformPoints(smallDistance.bounds().scaled(1.5), count / 4, 5);
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const RepeatStats brute =
        microsPerQuery(pts, reps, false, [&](const Vec3& p) { return smallDistance.queryBruteForce(p).signedDistance; });
    const RepeatStats fast =
        microsPerQuery(pts, reps, false, [&](const Vec3& p) { return smallDistance.query(p).signedDistance; });
    BenchResult same = timedResult("field.exact_query.brute_force_same_mesh", fast, "us/query", 1);
    same.peer = "brute force, same 1,280-triangle sphere";
    same.peerValue = brute.median;
    same.extra = {{"mesh", "sphere.obj"}, {"triangles", small.triangles.size()}, {"points", pts.size()},
                  {"peer_min", brute.min}, {"peer_max", brute.max}};
    out.push_back(same);
  }
  return out;
}

BenchResults fieldSculptScalingCase(const BenchOptions& options) {
  const std::size_t count = options.quick ? 4000 : 50000;
  const int reps = options.quick ? 3 : 5;
  const TriangleMesh mesh = paperScaleTorus();
  ProxyField sculpted(mesh);
  const double diag = sculpted.meshDistance().bounds().diagonal();
  const std::vector<Vec3> near = nearSurfacePoints(mesh, 0.02 * diag, count, 2);
  // Radius 1% of the diagonal, four points each, both signs: about 4 overlap a surface point at 10,000.
  const std::vector<SculptStroke> sculpts = surfaceSculpts(mesh, 10000, 0.01 * diag, 4);
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const auto q = [&](const Vec3& p) { return sculpted.sample(p).value; };
  BenchResults out;
  RepeatStats base;
  std::size_t added = 0;
  for (const std::size_t target : {std::size_t{0}, std::size_t{100}, std::size_t{1000}, std::size_t{10000}}) {
    while (added < target) sculpted.addSculpt(sculpts[added++]);
    const RepeatStats us = microsPerQuery(near, reps, false, q);
    if (target == 0) {
      base = us;
      continue;
    }
    BenchResult r = timedResult(target == 10000 ? "field.sculpt_scaling"
                                                : "field.sculpt_scaling." + std::to_string(target) + "_strokes",
                                us, "us/query", 1);
    r.peer = "same points, no sculpt strokes";
    r.peerValue = base.median;
    r.extra = {{"sculpt_strokes", target}, {"points", count}, {"radius_world", 0.01 * diag}};
    out.push_back(r);
  }
  return out;
}

}  // namespace overcoat::bench
