#pragma once
// The parts of the `overcoat` Python module (overcoat_module.cpp joins them) and the objects
// they share. Every part is a thin layer over the C++ API: arguments are checked and
// converted, the GIL is released, and the library does the work.

#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/mesh_inspection.h"
#include "field/canvas_scene.h"
#include "paint/document.h"

namespace overcoat::python {

// overcoat.Mesh: a proxy mesh file, imported, validated and oriented.
struct MeshObject {
  std::string path;  // as given
  std::string name;  // the proxy name a field of it gets (the file's stem)
  cli::InspectedMesh inspected;
};

// What overcoat.Field and every overcoat.CachedField of it share: the exact field and the
// lock that keeps sculpt edits (exclusive) from overlapping queries (shared), which the
// exact field requires (cache/field_cache.h).
struct FieldHost {
  CanvasScene scene;  // holds the one proxy
  Proxy* proxy = nullptr;
  std::string source;  // the mesh file, for compare's "source"
  mutable std::shared_mutex mutex;
};

// overcoat.Painting: an editable painting (the CLI's and the app's Document) and, when it
// came from overcoat.paint, the replay's report.
struct PaintingObject {
  std::unique_ptr<Document> document;
  std::optional<nlohmann::json> report;
  std::string folder = ".";  // where relative proxy files are written from (its file's folder)
  mutable std::mutex mutex;  // one call at a time: a Document is not thread-safe (lockPainting)
};

// Locks `p` for one call. A re-embed holds the lock and takes the GIL between its steps
// (Ctrl+C: python_interrupter.h), so no thread may wait for the lock while it holds the GIL:
// the GIL is released for the wait when held.
inline std::unique_lock<std::mutex> lockPainting(const PaintingObject& p) {
  std::unique_lock lock(p.mutex, std::defer_lock);
  if (PyGILState_Check()) {
    pybind11::gil_scoped_release release;
    lock.lock();
  } else {
    lock.lock();
  }
  return lock;
}

void bindMesh(pybind11::module_& m);
void bindFields(pybind11::module_& m);
void bindPainting(pybind11::module_& m);
void bindRender(pybind11::module_& m);

}  // namespace overcoat::python
