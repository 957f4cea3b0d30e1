#include "field/canvas_scene.h"

#include "util/error.h"

namespace overcoat {

Proxy& CanvasScene::addProxy(const std::string& name, const std::string& path, const Mat4& worldFromMesh) {
  MeshImportOptions options;
  options.worldFromMesh = worldFromMesh;
  Proxy& p = addProxy(name, importMesh(path, options));
  p.file = path;
  p.worldFromMesh = worldFromMesh;
  return p;
}

Proxy& CanvasScene::addProxy(const std::string& name, TriangleMesh mesh) {
  if (find(name)) throw ArgumentError("proxy '" + name + "'", "a proxy of this name already exists");
  auto proxy = std::make_unique<Proxy>();
  proxy->name = name;
  proxy->report = prepareProxyMesh(mesh);
  if (proxy->report.degenerate == proxy->report.triangles)
    throw ArgumentError("proxy '" + name + "'", "every triangle is degenerate: the mesh has no surface");
  proxy->field = std::make_unique<ProxyField>(std::move(mesh));
  proxies_.push_back(std::move(proxy));
  return *proxies_.back();
}

bool CanvasScene::remove(const std::string& name) {
  return std::erase_if(proxies_, [&](const std::unique_ptr<Proxy>& p) { return p->name == name; }) > 0;
}

Proxy* CanvasScene::find(const std::string& name) {
  for (auto& p : proxies_)
    if (p->name == name) return p.get();
  return nullptr;
}

const Proxy* CanvasScene::find(const std::string& name) const {
  return const_cast<CanvasScene*>(this)->find(name);
}

}  // namespace overcoat
