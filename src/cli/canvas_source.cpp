#include "cli/canvas_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

#include "field/canvas_scene.h"
#include "paint/document_canvas.h"
#include "paint/painting.h"
#include "util/error.h"

namespace overcoat::cli {

namespace {

// A painting's proxy with its sculpt strokes: the canvas its strokes were embedded in. Only
// the chosen proxy is loaded.
std::unique_ptr<CanvasSource> loadPaintingCanvas(const std::string& path, const std::string& proxyName) {
  const Painting painting = loadPainting(path);
  const auto& proxies = painting.input.proxies;
  const ScriptProxy* chosen = nullptr;
  if (proxyName.empty()) {
    if (proxies.size() != 1) {
      std::string names;
      for (const ScriptProxy& p : proxies) names += (names.empty() ? "'" : ", '") + p.name + "'";
      throw ArgumentError("--proxy", path + " holds " + std::to_string(proxies.size()) + " proxies (" + names +
                                         "): name one with --proxy");
    }
    chosen = &proxies.front();
  } else if (!(chosen = painting.input.findProxy(proxyName))) {
    throw ArgumentError("--proxy", "no proxy named '" + proxyName + "' in " + path);
  }
  DocumentState state = Document(painting).state();
  state.proxies = {*chosen};
  DocumentCanvas canvas;
  canvas.sync(state);
  canvas.rethrowError(chosen->name);  // the loader's own error, naming the mesh file
  auto source = std::make_unique<CanvasSource>();
  source->name = chosen->name;
  source->field = canvas.sharedExactField(chosen->name);
  return source;
}

}  // namespace

std::unique_ptr<CanvasSource> loadCanvasSource(const std::string& path, const std::string& proxyName) {
  const std::filesystem::path p(path);
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".json" || ext == ".cbor") return loadPaintingCanvas(path, proxyName);
  CanvasScene scene;
  const Proxy& proxy = scene.addProxy(proxyNameOfMeshFile(path), path);
  if (!proxyName.empty() && proxyName != proxy.name)
    throw ArgumentError("--proxy", "no proxy named '" + proxyName + "' in " + path + " (a mesh file holds one proxy, '" +
                                       proxy.name + "')");
  auto source = std::make_unique<CanvasSource>();
  source->name = proxy.name;
  source->field = proxy.field;
  return source;
}

std::string proxyNameOfMeshFile(const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  return stem.empty() ? "proxy" : stem;
}

std::string flagNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void checkVoxelsAcross(const ProxyField& field, double voxelWorld) {
  const double across = field.meshDistance().bounds().diagonal() / voxelWorld;
  if (across > kMaxVoxelsAcross)
    throw ArgumentError("--voxel", flagNumber(voxelWorld) + " gives " + flagNumber(across) +
                                       " voxels across the proxy; at most " + std::to_string(int(kMaxVoxelsAcross)));
}

}  // namespace overcoat::cli
