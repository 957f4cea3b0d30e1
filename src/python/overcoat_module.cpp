// The `overcoat` Python module: the C++ API for people who compare fields and run benchmarks
// from numpy, Jupyter and matplotlib (docs/python.md). A thin layer: every answer comes from
// the library functions the CLI uses.

#include "python/module_parts.h"
#include "python/python_errors.h"

PYBIND11_MODULE(overcoat, m) {
  m.doc() = R"doc(OverCoat-VDB: 3D painting on an implicit canvas (SIGGRAPH 2011), with a sparse OpenVDB cache.

Mesh.load -> Field (exact) -> CachedField (sparse cache); compare(); Painting.load / paint()
-> strokes as numpy arrays, save(), reembed(); render() -> an (h, w, 4) uint8 image.)doc";
  m.attr("__version__") = OVERCOAT_VERSION;
  overcoat::python::bindErrors(m);
  overcoat::python::bindMesh(m);
  overcoat::python::bindFields(m);
  overcoat::python::bindPainting(m);
  overcoat::python::bindRender(m);
}
