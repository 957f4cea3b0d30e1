#include "cli/canvas_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "util/error.h"

namespace overcoat::cli {

std::unique_ptr<CanvasSource> loadCanvasSource(const std::string& path, const std::string& proxyName) {
  const std::filesystem::path p(path);
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".json")
    throw FormatError(path, "", "paintings are not supported by this command yet; pass a proxy mesh file "
                                "(OBJ, PLY, STL, glTF/GLB, OFF, FBX)");
  auto source = std::make_unique<CanvasSource>();
  const std::string stem = p.stem().string().empty() ? "proxy" : p.stem().string();
  const Proxy& proxy = source->scene.addProxy(stem, path);
  if (!proxyName.empty() && proxyName != proxy.name)
    throw ArgumentError("--proxy", "no proxy named '" + proxyName + "' in " + path + " (a mesh file holds one proxy, '" +
                                       proxy.name + "')");
  source->proxy = &proxy;
  return source;
}

}  // namespace overcoat::cli
