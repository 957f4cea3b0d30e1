#pragma once
// What the renderer draws of a painting: its cameras, paint strokes, proxies (for the
// preview) and sculpt strokes (for the sculpted preview), read from an
// "overcoat-painting" v1 JSON document (issue 4). Independent of the paint module's own
// document model so either can change; the lead may later build a RenderScene from it.

#include <string>
#include <vector>

#include "geometry/aabb.h"
#include "render/render_camera.h"
#include "render/render_stroke.h"

namespace overcoat {

struct RenderProxy {
  std::string name;
  std::string file;                       // as written in the painting
  std::string resolvedPath;               // file, relative to the painting's folder
  Mat4 worldFromMesh = Mat4::Identity();  // column-major
};

struct RenderSculpt {
  std::string proxy;                      // the proxy it reshapes
  std::vector<Vec3> pointsWorld;          // centerline, world units
  double radius = 0.0;                    // R, world units
  double amplitude = 0.0;                 // K, field units
};

struct RenderScene {
  std::string sourcePath;                 // the painting file, for messages
  std::vector<RenderCamera> cameras;
  std::vector<RenderStroke> strokes;      // in the document's order
  std::vector<RenderProxy> proxies;
  std::vector<RenderSculpt> sculpts;

  // The camera with this name, or nullptr.
  const RenderCamera* findCamera(const std::string& name) const;
  // Bounds of every stroke point and sculpt point (world units); empty if there are none.
  Aabb contentBounds() const;
};

// Largest image side a painting or a flag may ask for, pixels.
inline constexpr int kMaxImageSidePixels = 16384;

// Reads a painting document. Throws IoError when the file cannot be read and FormatError
// naming the file, the JSON path (e.g. "strokes[3].points[2]") and the problem for bad
// JSON, a wrong format or version, missing keys, wrong types, non-finite numbers,
// out-of-range values or arrays whose lengths disagree.
RenderScene loadRenderScene(const std::string& path);

// The same from JSON text; `fileForMessages` names it in errors and `folder` is where
// relative proxy files are resolved from.
RenderScene parseRenderScene(const std::string& jsonText, const std::string& fileForMessages,
                             const std::string& folder);

}  // namespace overcoat
