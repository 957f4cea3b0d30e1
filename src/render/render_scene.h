#pragma once
// What the renderer draws of a painting: its cameras, its paint strokes as the splat
// generator takes them, its proxies (for the preview) and its sculpt strokes (for the
// sculpted preview). Built from the paint module's Painting (src/paint/painting.h), the one
// loader and validator of painting files, or by the app from its live document.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "geometry/aabb.h"
#include "paint/painting.h"
#include "render/brush_textures.h"
#include "render/render_stroke.h"

namespace overcoat {

class DocumentCanvas;
class ProxyField;

// A proxy's sculpted field as the caller's canvas holds it (its mesh, in world units, is
// field->meshDistance().mesh()), for the proxy preview. The renderer never loads a file.
struct RenderProxy {
  std::string name;
  std::shared_ptr<const ProxyField> field;
};

struct RenderScene {
  std::string sourcePath;                 // the painting file, for messages ("" when built in memory)
  std::vector<ScriptCamera> cameras;      // named cameras, in the painting's order
  std::vector<RenderStroke> strokes;      // in paint order
  std::vector<ScriptProxy> proxies;       // path resolved; hidden ones (visible == false) are not previewed
  std::vector<PaintingSculpt> sculpts;
  // The fields of the visible proxies, given by attachProxyFields(); a visible proxy with
  // none is not previewed.
  std::vector<RenderProxy> proxyFields;
  double depthOffsetWorld = kDefaultDepthOffsetWorld;  // the painting's C of eq. 10
  SplatOrder splatOrder = kDefaultSplatOrder;          // and which way it shifts the splats
  // The brush tip images the strokes use (RenderStroke::brush.tip indexes them), read at
  // kBrushTipTexturePixels, with their files; and, when tips may be missing, why a tip
  // could not be read (its strokes then draw their shape).
  std::vector<BrushTexture> brushTips;
  std::vector<std::string> brushTipFiles;
  std::vector<std::filesystem::file_time_type> brushTipTimes;  // when each was read
  std::vector<std::string> brushTipErrors;

  // The camera with this name, or nullptr.
  const ScriptCamera* findCamera(const std::string& name) const;
  // "front, side": the camera names, for messages; "none" when there are none.
  std::string cameraNames() const;
  // Bounds of every stroke point and sculpt point (world units); empty if there are none.
  Aabb contentBounds() const;
  // The field of proxy `name` (nullptr: none attached).
  const RenderProxy* findProxyField(const std::string& name) const;
};

// Largest image side a painting or a flag may ask for, pixels.
inline constexpr int kMaxImageSidePixels = 16384;

// The render view of a validated painting, with its brush tip images read. `file` names it
// in errors. Throws FormatError (file, JSON path, problem) for what the painting allows but
// the renderer cannot draw: a camera larger than kMaxImageSidePixels, a sequence number
// beyond the renderer's range, and, unless `allowMissingTips` (the app: such strokes then
// draw their shape, and brushTipErrors says why), a tip image that cannot be read (the
// loader's message) or more than kMaxBrushTips of them. Tips `previous` read from the same
// unchanged files are reused (the app rebuilds its scene on every change).
RenderScene renderSceneFromPainting(const Painting& painting, const std::string& file, bool allowMissingTips = false,
                                    const RenderScene* previous = nullptr);
// The same, moving each stroke's points, rays, widths and pressures out of `painting`
// instead of copying them (a painting of a million strokes is gigabytes); the rest of the
// painting stays as it was, for attachPaintingProxies.
RenderScene renderSceneFromPainting(Painting&& painting, const std::string& file, bool allowMissingTips = false,
                                    const RenderScene* previous = nullptr);

// Gives the scene the field of each of its visible proxies from `canvas`, which has synced
// the same painting (canvasOfPainting, or the app's live canvas). requireAll: throws the
// loader's IoError/FormatError for a visible proxy the canvas could not load; otherwise
// such a proxy is left without a preview (the caller has said why).
void attachProxyFields(RenderScene& scene, const DocumentCanvas& canvas, bool requireAll);

// The exact canvas of `painting`'s proxies, with its sculpts, attached to `scene` (the
// painting's render view) for the proxy preview. Throws the loader's IoError/FormatError
// naming the file of a visible proxy that cannot be loaded. The scene holds the fields
// (shared), so the canvas itself is not kept.
void attachPaintingProxies(RenderScene& scene, const Painting& painting);

// Reads a painting file (loadPainting: IoError when it cannot be read, FormatError naming
// the file, the JSON path and the problem otherwise) and builds its render view.
RenderScene loadRenderScene(const std::string& path);

// The same from parsed JSON; `file` names it in errors and relative proxy files are
// resolved against `folder`.
RenderScene parseRenderScene(const nlohmann::json& json, const std::string& file, const std::string& folder);

}  // namespace overcoat
