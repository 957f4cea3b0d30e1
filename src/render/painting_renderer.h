#pragma once
// One frame of a painting (paper 3.5): generate the splats for the view, sort all of them
// back to front by eq. 10, composite them with premultiplied over into an offscreen
// target; optionally the proxy preview (translucent, sculpted) and the centerlines on top.
// The class keeps GL resources and proxy previews between frames (turntables, the app);
// renderPainting() is the one-off form.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/gl_context.h"
#include "render/render_scene.h"
#include "render/rgba_image.h"
#include "render/sculpted_proxy_mesh.h"
#include "render/splat_renderer.h"
#include "render/splat_sorter.h"

namespace overcoat {

class ProxyMeshRenderer;
class SplatGenerator;
struct SplatList;
class CenterlineRenderer;
class RenderTarget;

// The level preview (the app's level slider, docs/app.md): one proxy's mesh moved onto a
// level set of its sculpted field (SculptedPreviewOptions::level), drawn translucent.
struct LevelPreview {
  std::string proxy;   // the proxy's name in the scene
  double level = 0.0;  // field units (0: the sculpted surface, > 0 outside)
  bool operator==(const LevelPreview&) const = default;
};

struct RenderOptions {
  Vec4 background = Vec4(1.0, 1.0, 1.0, 1.0);  // straight RGBA 0..1
  std::optional<double> depthOffset;           // C of eq. 10, world units; empty: the painting's
  bool showStrokes = true;
  bool showProxies = false;                    // translucent, sculpted proxy preview over the painting
  bool showCenterlines = false;                // stroke centerlines over everything
  Vec4 proxyColor = Vec4(0.55, 0.62, 0.75, 0.4);  // straight RGB and opacity of the preview
  // Drawn over everything else, also when showProxies is off; nothing for an unknown or
  // hidden proxy.
  std::optional<LevelPreview> levelPreview;
  Vec4 levelPreviewColor = Vec4(0.95, 0.55, 0.15, 0.35);  // straight RGB and opacity
  SplatSortAlgorithm sort = kDefaultSplatSort;
};

struct FrameTimings {
  double generateSeconds = 0.0;   // splat generation (CPU)
  double sortSeconds = 0.0;       // back-to-front sort (CPU)
  double drawSeconds = 0.0;       // gather + upload + draw, until glFinish returns
  double readbackSeconds = 0.0;   // glReadPixels into the image
  std::size_t splats = 0;
  double depthOffset = 0.0;       // the C used
};

// What the proxy preview built for one proxy.
struct ProxyPreviewInfo {
  std::string name;
  std::size_t baseTriangles = 0;
  std::size_t previewTriangles = 0;
  std::size_t sculpts = 0;
  SculptedPreviewStats sculpted;
};

class PaintingRenderer {
 public:
  // Keeps references to `context` (current on this thread) and `scene`, which must outlive
  // the renderer. Compiles shaders; throws GlError. `splatOptions` picks the splat
  // primitive and mask source (auto: the fastest measured for the renderer in use).
  PaintingRenderer(GlContext& context, const RenderScene& scene, const SplatRendererOptions& splatOptions = {});
  ~PaintingRenderer();
  PaintingRenderer(const PaintingRenderer&) = delete;
  PaintingRenderer& operator=(const PaintingRenderer&) = delete;

  // Renders the painting through `camera` at the camera's size. Throws GlError (size
  // beyond the implementation, GL failure) and, the first time proxies are shown,
  // IoError/FormatError for a proxy file that cannot be read.
  RgbaImage render(const Camera& camera, const RenderOptions& options, FrameTimings* timings = nullptr);

  // Loads every visible proxy and builds its (sculpted) preview mesh, once (hidden ones,
  // ScriptProxy::visible == false, are left out). Called by render()
  // when proxies are shown. Throws IoError/FormatError naming the proxy file.
  void prepareProxies();
  const std::vector<ProxyPreviewInfo>& proxyPreviews() const { return previews_; }
  // The level preview mesh of `preview.proxy` at `preview.level`, built on first use and
  // kept until another proxy or level is asked for (the scene, sculpts included, is fixed
  // for the renderer's life, so that is the whole cache key). nullptr for an unknown or
  // hidden proxy. Throws IoError/FormatError naming the proxy file.
  const PreviewMesh* levelPreviewMesh(const LevelPreview& preview);
  // How many level preview meshes were built: once per proxy and level, not per frame.
  std::size_t levelPreviewBuilds() const { return levelPreviewBuilds_; }
  const SplatRenderer& splatRenderer() const { return *splats_; }

 private:
  GlContext& context_;
  const RenderScene& scene_;
  std::unique_ptr<SplatGenerator> generator_;  // scratch kept between frames
  std::unique_ptr<SplatList> frameSplats_;
  std::unique_ptr<SplatRenderer> splats_;
  std::unique_ptr<ProxyMeshRenderer> proxies_;
  std::unique_ptr<CenterlineRenderer> centerlines_;
  std::unique_ptr<RenderTarget> target_;
  std::vector<ProxyPreviewInfo> previews_;
  Aabb proxyBounds_;
  bool proxiesPrepared_ = false;

  // A proxy's mesh (world units) and its field with the scene's sculpts, loaded once.
  struct LoadedProxy;
  const LoadedProxy& loadProxy(const ScriptProxy& proxy);
  std::vector<std::unique_ptr<LoadedProxy>> loaded_;
  std::unique_ptr<ProxyMeshRenderer> levelMesh_;   // holds the one mesh of levelKey_
  std::optional<LevelPreview> levelKey_;
  PreviewMesh levelPreview_;
  Aabb levelBounds_;
  std::size_t levelPreviewBuilds_ = 0;
};

// Renders one image of `scene` through `camera` in a fresh headless context (auto backend).
RgbaImage renderPainting(const RenderScene& scene, const Camera& camera, const RenderOptions& options);

}  // namespace overcoat
