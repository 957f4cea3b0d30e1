#pragma once
// A scene of proxies, each with its own canvas field. A stroke is painted into one chosen
// proxy's canvas, named by the proxy.

#include <memory>
#include <string>
#include <vector>

#include "field/proxy_field.h"
#include "mesh/mesh_import.h"
#include "mesh/mesh_validation.h"

namespace overcoat {

struct Proxy {
  std::string name;
  std::string file;                      // as given by the user (relative paths kept)
  Mat4 worldFromMesh = Mat4::Identity(); // column-major
  MeshReport report;
  std::shared_ptr<ProxyField> field;    // shared with views that draw it (the proxy preview)
};

class CanvasScene {
 public:
  // Imports, validates and adds a proxy. Throws IoError/FormatError from the loader, and
  // ArgumentError for a duplicate name or a mesh with no usable triangle.
  Proxy& addProxy(const std::string& name, const std::string& path, const Mat4& worldFromMesh = Mat4::Identity());
  // Adds a proxy from a mesh already in memory (world units).
  Proxy& addProxy(const std::string& name, TriangleMesh mesh);

  // Removes the proxy of this name; false when there is none.
  bool remove(const std::string& name);

  // The proxy with this name, or nullptr.
  Proxy* find(const std::string& name);
  const Proxy* find(const std::string& name) const;
  const std::vector<std::unique_ptr<Proxy>>& proxies() const { return proxies_; }

 private:
  std::vector<std::unique_ptr<Proxy>> proxies_;
};

}  // namespace overcoat
