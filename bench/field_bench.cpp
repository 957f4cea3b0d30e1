// Exact field benchmark (issue 2): signed distance queries per second on a ~100k-triangle
// mesh, single thread and all threads, uniform and near-surface points; query time against
// the number of sculpt strokes; brute force on a small mesh for the ratio. Prints figures.

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <cstdio>

#include "bench_meshes.h"
#include "bench_timer.h"
#include "cgal_peer.h"
#include "field/proxy_field.h"
#include "mesh/mesh_import.h"
#include "mesh/mesh_validation.h"

using namespace overcoat;
using namespace overcoat::bench;

namespace {

volatile double sink = 0.0;  // keeps the compiler from dropping the queries

template <typename Query>
double microsPerQuery(const std::vector<Vec3>& points, bool parallel, Query&& query) {
  const double s = medianSeconds(3, [&] {
    if (parallel) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 256), [&](const auto& r) {
        double local = 0.0;
        for (std::size_t i = r.begin(); i != r.end(); ++i) local += query(points[i]);
        sink = sink + local;
      });
    } else {
      double local = 0.0;
      for (const Vec3& p : points) local += query(p);
      sink = sink + local;
    }
  });
  return 1e6 * s / static_cast<double>(points.size());
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const std::size_t count = quick ? 20000 : 200000;
  std::printf("# field_bench: %s\n", machineDescription().c_str());

  TriangleMesh mesh = bumpyTorus(320, 160);
  prepareProxyMesh(mesh);
  const double t0 = nowSeconds();
  ProxyField field(mesh);
  const double buildSeconds = nowSeconds() - t0;
  const MeshDistance& distance = field.meshDistance();
  const double diag = distance.bounds().diagonal();
  std::printf("mesh: bumpy torus, %zu triangles, diagonal %.3f; BVH + coarse grid built in %.3f s\n",
              mesh.triangles.size(), diag, buildSeconds);

  const std::vector<Vec3> uniform = uniformPoints(distance.bounds().scaled(1.5), count, 1);
  const std::vector<Vec3> near = nearSurfacePoints(mesh, 0.02 * diag, count, 2);

  const double c0 = nowSeconds();
  const CgalClosestPoint cgal(mesh);
  std::printf("CGAL AABB tree (peer) built in %.3f s\n", nowSeconds() - c0);

  std::printf("\n%-44s %12s %12s\n", "exact signed query (us/query)", "1 thread", "all threads");
  struct Row {
    const char* name;
    const std::vector<Vec3>* points;
    bool seeded;
  };
  for (const Row& row : {Row{"uniform in 1.5x bbox, coarse-grid seed", &uniform, true},
                         Row{"uniform in 1.5x bbox, unseeded Embree", &uniform, false},
                         Row{"within 2% of diagonal, coarse-grid seed", &near, true},
                         Row{"within 2% of diagonal, unseeded Embree", &near, false},
                         Row{"uniform in 1.5x bbox, CGAL closest point", &uniform, false},
                         Row{"within 2% of diagonal, CGAL closest point", &near, false}}) {
    const bool isCgal = std::string(row.name).find("CGAL") != std::string::npos;
    const auto q = [&](const Vec3& p) {
      if (isCgal) return cgal.distance(p);
      return row.seeded ? distance.query(p).signedDistance : distance.queryUnseeded(p).signedDistance;
    };
    double single;
    {
      tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      single = microsPerQuery(*row.points, false, q);
    }
    const double all = microsPerQuery(*row.points, true, q);
    std::printf("%-44s %12.3f %12.3f   (%.2f M queries/s on all threads)\n", row.name, single, all, 1.0 / all);
  }

  // Coherent queries: successive points of a walk, each seeded with the previous distance
  // plus the distance moved (how the tracer and optimizer query).
  {
    std::vector<Vec3> walk(count);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g(0.0, 1.0);
    Vec3 p = near[0];
    for (Vec3& w : walk) w = p = p + 0.002 * diag * Vec3(g(rng), g(rng), g(rng)).normalized();
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    FieldQueryHint hint;
    const double us = microsPerQuery(walk, false, [&](const Vec3& x) { return field.sampleProxy(x, &hint).value; });
    std::printf("%-44s %12.3f\n", "coherent walk near surface, hinted", us);
  }

  // Sculpt scaling: query time with 0..10,000 sculpt strokes of radius 1% of the diagonal
  // (about 4 overlap at a surface point at 10,000), near-surface points.
  std::printf("\n%-44s %12s %10s\n", "sculpted field sample (us/query, 1 thread)", "us", "vs 0");
  const std::vector<SculptStroke> sculpts = surfaceSculpts(mesh, 10000, 0.01 * diag, 4);
  ProxyField sculpted(mesh);
  double base = 0.0;
  std::size_t added = 0;
  for (std::size_t target : {0, 100, 1000, 10000}) {
    while (added < target) sculpted.addSculpt(sculpts[added++]);
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const double us = microsPerQuery(near, false, [&](const Vec3& p) { return sculpted.sample(p).value; });
    if (target == 0) base = us;
    std::printf("%-44s %12.3f %9.2fx\n", (std::to_string(target) + " sculpt strokes").c_str(), us, us / base);
  }

  // Brute force on a small mesh: every triangle tested, against the BVH query.
  {
    TriangleMesh small = importMesh(std::string(OVERCOAT_DATA_DIR) + "/meshes/sphere.obj");
    prepareProxyMesh(small);
    const MeshDistance smallDistance(small);
    const std::vector<Vec3> pts = uniformPoints(smallDistance.bounds().scaled(1.5), count / 10, 5);
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const double brute = microsPerQuery(pts, false, [&](const Vec3& p) { return smallDistance.queryBruteForce(p).signedDistance; });
    const double fast = microsPerQuery(pts, false, [&](const Vec3& p) { return smallDistance.query(p).signedDistance; });
    std::printf("\nbrute force, %zu-triangle sphere: %.2f us/query; BVH %.3f us/query; ratio %.0fx\n",
                small.triangles.size(), brute, fast, brute / fast);
  }
  return 0;
}
