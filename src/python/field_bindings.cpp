// overcoat.Field (exact), overcoat.CachedField (the sparse cache of one) and
// overcoat.compare: sample, trace, sculpt and compare from numpy arrays.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>

#include "cache/field_cache.h"
#include "cli/field_comparison.h"
#include "embed/sculpt_tool.h"
#include "field/sample_in_parallel.h"
#include "paint/paint_report.h"
#include "python/json_to_python.h"
#include "python/module_parts.h"
#include "python/numpy_arrays.h"
#include "python/python_errors.h"
#include "util/error.h"

namespace py = pybind11;

namespace overcoat::python {
namespace {

using HostPtr = std::shared_ptr<FieldHost>;

struct CachedFieldObject {
  HostPtr host;
  std::unique_ptr<FieldCache> cache;
};

// (values (N,), gradients (N, 3)) of `field` at `points`, in parallel without the GIL.
py::tuple sample(const CanvasField& field, const FieldHost& host, const py::object& points) {
  const PointsView view(points, "points");
  const auto n = static_cast<py::ssize_t>(view.size());
  py::array_t<double> values(n);
  py::array_t<double> gradients({n, py::ssize_t{3}});
  double* v = values.mutable_data();
  double* g = gradients.mutable_data();
  {
    py::gil_scoped_release release;
    std::shared_lock lock(host.mutex);
    sampleInParallel(
        field, view.size(), [&](std::size_t i) { return view[i]; },
        [&](std::size_t i, const FieldSample& s) {
          v[i] = s.value;
          for (int k = 0; k < 3; ++k) g[3 * i + k] = s.gradient[k];
        });
  }
  return py::make_tuple(values, gradients);
}

// (hit (N,) bool, t (N,), points (N, 3)): the frontmost crossing of `level` along each ray.
py::tuple trace(const CanvasField& field, const FieldHost& host, const py::object& origins,
                const py::object& dirs, double level, std::optional<double> tMax) {
  const PointsView o(origins, "origins");
  const PointsView d(dirs, "dirs");
  if (d.size() != o.size())
    throwValueError("dirs", "has " + std::to_string(d.size()) + " rows, origins " + std::to_string(o.size()));
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!(d[i].norm() > 0.0)) throwValueError("dirs", "row " + std::to_string(i) + " has zero length");
  if (!std::isfinite(level)) throwValueError("level", "must be finite");
  if (tMax && !(*tMax > 0.0 && std::isfinite(*tMax))) throwValueError("t_max", "must be positive and finite");
  const auto n = static_cast<py::ssize_t>(o.size());
  py::array_t<bool> hit(n);
  py::array_t<double> t(n);
  py::array_t<double> at({n, py::ssize_t{3}});
  bool* h = hit.mutable_data();
  double* tv = t.mutable_data();
  double* p = at.mutable_data();
  SphereTraceOptions options;
  if (tMax) options.tMax = *tMax;
  {
    py::gil_scoped_release release;
    std::shared_lock lock(host.mutex);
    tbb::parallel_for(std::size_t{0}, o.size(), [&](std::size_t i) {
      const Vec3 direction = d[i].normalized();
      const SphereTraceResult r = field.traceLevel(o[i], direction, level, 0.0, options);
      h[i] = r.hit();
      tv[i] = r.hit() ? r.t : std::nan("");
      const Vec3 q = r.hit() ? Vec3(o[i] + r.t * direction) : Vec3(Vec3::Constant(std::nan("")));
      for (int k = 0; k < 3; ++k) p[3 * i + k] = q[k];
    });
  }
  return py::make_tuple(hit, t, at);
}

// The sculpt tool's stroke (K measured so the surface moves by `height`), added to the field.
double addSculpt(FieldHost& host, const py::object& points, double radius, double height) {
  std::vector<Vec3> centerline = PointsView(points, "points").toVector();
  py::gil_scoped_release release;
  std::unique_lock lock(host.mutex);
  SculptStroke stroke = makeSculptStroke(*host.proxy->field, std::move(centerline), height, radius);
  const double amplitude = stroke.amplitude;
  host.proxy->field->addSculpt(std::move(stroke));
  return amplitude;
}

void undoSculpt(FieldHost& host) {
  py::gil_scoped_release release;
  std::unique_lock lock(host.mutex);
  if (host.proxy->field->sculpts().empty()) throw ArgumentError("undo_sculpt", "the field has no sculpt stroke");
  host.proxy->field->removeLastSculpt();
}

py::list sculptList(const FieldHost& host) {
  std::shared_lock lock(host.mutex);
  py::list out;
  for (const SculptStroke& s : host.proxy->field->sculpts())
    out.append(py::dict(py::arg("points") = pointsArray(s.pointsWorld), py::arg("radius") = s.radius,
                        py::arg("amplitude") = s.amplitude));
  return out;
}

py::tuple boundsTuple(const Aabb& b) { return py::make_tuple(vectorArray(b.lo), vectorArray(b.hi)); }

const char* kSampleDoc = R"doc(Value and gradient at each point.

points: (N, 3) float64 array, world units (any strides; read in place).
Returns (values (N,), gradients (N, 3)), both float64. Runs on every core without the GIL.)doc";
const char* kTraceDoc = R"doc(The frontmost crossing of f = level along each ray origin + t * dir, t >= 0.

origins, dirs: (N, 3) float64 arrays (dirs need not be unit length).
t_max: furthest depth, world units (default: where the ray leaves the field's box).
Returns (hit (N,) bool, t (N,) float64 along the unit direction, points (N, 3)); NaN where
nothing was hit.)doc";
const char* kAddSculptDoc = R"doc(Adds a sculpt stroke along the polyline `points` ((N, 3) float64, world units) of
radius `radius` (world units) that moves the surface by `height` (world units; negative
digs), as the sculpt tool does: K is measured on the field as it is now. Returns K.
Raises ArgumentError for a non-positive radius or |height| >= radius.)doc";

}  // namespace

void bindFields(py::module_& m) {
  py::class_<FieldHost, HostPtr>(m, "Field", R"doc(
The exact canvas field of one proxy, f = f_P - sum_j K_j C(r_j, R_j) (paper eqs. 6-8),
evaluated analytically on every query: the truth the cache is checked against.)doc")
      .def(py::init([](const MeshObject& mesh) {
             auto host = std::make_shared<FieldHost>();
             host->source = mesh.path;
             TriangleMesh copy = mesh.inspected.mesh;
             py::gil_scoped_release release;
             host->proxy = &host->scene.addProxy(mesh.name, std::move(copy));
             return host;
           }),
           py::arg("mesh"), "The exact field of `mesh` (builds its BVH).")
      .def(
          "sample", [](const FieldHost& h, const py::object& p) { return sample(*h.proxy->field, h, p); },
          py::arg("points"), kSampleDoc)
      .def(
          "trace",
          [](const FieldHost& h, const py::object& o, const py::object& d, double level, std::optional<double> tMax) {
            return trace(*h.proxy->field, h, o, d, level, tMax);
          },
          py::arg("origins"), py::arg("dirs"), py::arg("level") = 0.0, py::arg("t_max") = py::none(), kTraceDoc)
      .def("add_sculpt", &addSculpt, py::arg("points"), py::arg("radius"), py::arg("height"), kAddSculptDoc)
      .def("undo_sculpt", &undoSculpt, "Removes the last sculpt stroke. Raises ArgumentError when there is none.")
      .def_property_readonly("sculpts", &sculptList,
                             "The sculpt strokes, oldest first: dicts of points (N, 3), radius and amplitude (K).")
      .def_property_readonly(
          "bounds", [](const FieldHost& h) { return boundsTuple(h.proxy->field->bounds()); },
          "(lo, hi): the box holding the proxy and every sculpt's support, world units.")
      .def_property_readonly(
          "name", [](const FieldHost& h) { return h.proxy->name; }, "The proxy's name (the mesh file's stem).")
      .def("__repr__", [](const FieldHost& h) {
        return "<overcoat.Field of '" + h.source + "': " + std::to_string(h.proxy->field->sculpts().size()) +
               " sculpts>";
      });

  py::class_<CachedFieldObject, std::shared_ptr<CachedFieldObject>>(m, "CachedField", R"doc(
The sparse OpenVDB cache of a Field (docs/cache.md): voxels near the active levels are filled
from the exact field as queries first need them; sculpt edits on the field are caught up by
the next query.)doc")
      .def(py::init([](const HostPtr& field, std::optional<double> voxelSize, double band, std::vector<double> levels,
                       double tolerance) {
             FieldCacheOptions options;
             if (voxelSize && !(*voxelSize > 0.0 && std::isfinite(*voxelSize)))
               throwValueError("voxel_size", "must be a positive number of world units");
             options.voxelSize = voxelSize.value_or(0.0);
             options.bandHalfWidthVoxels = band;
             options.toleranceVoxels = tolerance;
             auto out = std::make_shared<CachedFieldObject>();
             out->host = field;
             out->cache = std::make_unique<FieldCache>(*field->proxy->field, options);
             out->cache->setActiveLevels(std::move(levels));
             return out;
           }),
           py::arg("field"), py::arg("voxel_size") = py::none(), py::arg("band") = 3.0,
           py::arg("levels") = std::vector<double>{0.0}, py::arg("tolerance") = 0.05,
           R"doc(Caches `field`. voxel_size: world units (default: the proxy's bbox diagonal / 256);
band: half-width around each level, voxels; levels: the levels whose bands are cached;
tolerance: cached-vs-exact error, voxels, above which the embedder polishes.
Raises ArgumentError for values out of range.)doc")
      .def(
          "sample", [](const CachedFieldObject& c, const py::object& p) { return sample(*c.cache, *c.host, p); },
          py::arg("points"), kSampleDoc)
      .def(
          "trace",
          [](const CachedFieldObject& c, const py::object& o, const py::object& d, double level,
             std::optional<double> tMax) { return trace(*c.cache, *c.host, o, d, level, tMax); },
          py::arg("origins"), py::arg("dirs"), py::arg("level") = 0.0, py::arg("t_max") = py::none(), kTraceDoc)
      .def(
          "add_sculpt",
          [](CachedFieldObject& c, const py::object& p, double radius, double height) {
            return addSculpt(*c.host, p, radius, height);
          },
          py::arg("points"), py::arg("radius"), py::arg("height"),
          (std::string(kAddSculptDoc) + "\nThe stroke goes on the exact field; the cache catches up.").c_str())
      .def(
          "undo_sculpt", [](CachedFieldObject& c) { undoSculpt(*c.host); },
          "Removes the exact field's last sculpt stroke; the cache takes its kernel back.")
      .def(
          "stats",
          [](const CachedFieldObject& c) {
            std::shared_lock lock(c.host->mutex);
            return toPython(fieldCacheStatsToJson(c.cache->stats()));
          },
          "The cache's counters, under the keys of the paint report's \"caches\" entries.")
      .def(
          "cross_check",
          [](const CachedFieldObject& c, const py::object& points) {
            const std::vector<Vec3> p = PointsView(points, "points").toVector();
            std::vector<double> errors;
            {
              py::gil_scoped_release release;
              std::shared_lock lock(c.host->mutex);
              errors = c.cache->crossCheck(p);
            }
            return valuesArray(errors);
          },
          py::arg("points"), "|cached - exact| in voxels at each point (0 where the cache answers exactly).")
      .def_property_readonly(
          "voxel_size", [](const CachedFieldObject& c) { return c.cache->voxelSize(); }, "World units.")
      .def_property_readonly(
          "levels", [](const CachedFieldObject& c) { return c.cache->activeLevels(); }, "The cached levels.")
      .def_property_readonly(
          "field", [](const CachedFieldObject& c) { return c.host; }, "The exact Field it caches.")
      .def("__repr__", [](const CachedFieldObject& c) {
        return "<overcoat.CachedField of '" + c.host->source + "': voxel " + std::to_string(c.cache->voxelSize()) + ">";
      });

  // For bench/python_sample_overhead.py: the same batch through the C++ API, timed in C++.
  const auto timeBatch = [](const CanvasField& field, const FieldHost& host, const py::object& points, int repeats) {
    const std::vector<Vec3> p = PointsView(points, "points").toVector();
    py::gil_scoped_release release;
    std::shared_lock lock(host.mutex);
    std::vector<double> seconds;
    std::vector<FieldSample> out;
    for (int r = 0; r < std::max(1, repeats); ++r) {
      const auto start = std::chrono::steady_clock::now();
      field.sampleBatch(p, out);
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return seconds;
  };
  m.def(
      "_time_sample_batch",
      [timeBatch](const py::object& field, const py::object& points, int repeats) {
        if (py::isinstance<CachedFieldObject>(field)) {
          const auto& c = field.cast<const CachedFieldObject&>();
          return timeBatch(*c.cache, *c.host, points, repeats);
        }
        const auto& h = field.cast<const FieldHost&>();
        return timeBatch(*h.proxy->field, h, points, repeats);
      },
      py::arg("field"), py::arg("points"), py::arg("repeats") = 1,
      "Seconds of each of `repeats` runs of CanvasField::sampleBatch over `points` in C++ (for the overhead bench).");

  m.def(
      "compare",
      [](const HostPtr& field, long long samples, std::uint64_t seed, std::optional<double> voxelSize, double band,
         double level) {
        cli::FieldComparisonOptions options;
        options.samples = samples;
        options.seed = seed;
        options.voxelWorld = voxelSize.value_or(0.0);
        options.bandVoxels = band;
        options.level = level;
        nlohmann::json result;
        {
          py::gil_scoped_release release;
          std::shared_lock lock(field->mutex);
          result = cli::compareFields(*field->proxy->field, field->source, field->proxy->name, options,
                                      voxelSize.has_value());
        }
        return toPython(result);
      },
      py::arg("field"), py::arg("samples") = 10000, py::arg("seed") = 1, py::arg("voxel_size") = py::none(),
      py::arg("band") = 3.0, py::arg("level") = 0.0,
      R"doc(The sparse cache of `field` against `field` in the band around `level`: the dict
`overcoat compare --json` prints for the same mesh and flags (error, sign flips, speed, and
memory against OpenVDB's eager band). Raises ArgumentError naming the CLI flag for a value
out of range.)doc");
}

}  // namespace overcoat::python
