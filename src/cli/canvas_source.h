#pragma once
// The canvas a command works on, from its MESH_OR_PAINTING argument: a mesh file's field,
// or a painting's proxy with its sculpt strokes (through DocumentCanvas, the one owner of
// "a painting's proxies and sculpts become fields").

#include <memory>
#include <string>

#include "field/proxy_field.h"

namespace overcoat::cli {

struct CanvasSource {
  std::string name;                         // the proxy chosen by --proxy
  std::shared_ptr<const ProxyField> field;  // its exact field, with the painting's sculpts
};

// Loads `path` and picks the proxy named `proxyName` (empty: the only one). A mesh file
// becomes a one-proxy scene whose proxy is named after the file's stem; a painting (.json, or .cbor)
// gives the chosen proxy with the painting's sculpt strokes on it. Throws the loaders'
// IoError/FormatError, and ArgumentError for a proxy name the source does not hold (or
// none given for a painting of several proxies).
std::unique_ptr<CanvasSource> loadCanvasSource(const std::string& path, const std::string& proxyName);

// The name a mesh file's proxy gets: the file's stem ("proxy" when it has none).
std::string proxyNameOfMeshFile(const std::string& path);

// A flag value as the person typed it, more or less ("-1", "0.02", "nan"), for messages.
std::string flagNumber(double v);

// Most voxels across a proxy's bounding box a grid may have: keeps the eager comparison and
// exports within memory.
inline constexpr double kMaxVoxelsAcross = 4096.0;

// Throws ArgumentError naming --voxel when voxelWorld gives more than kMaxVoxelsAcross
// voxels across the proxy's bounding-box diagonal.
void checkVoxelsAcross(const ProxyField& field, double voxelWorld);

}  // namespace overcoat::cli
