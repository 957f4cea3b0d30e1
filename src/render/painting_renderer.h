#pragma once
// One frame of a painting (paper 3.5): generate the splats for the view, sort all of them
// back to front by eq. 10, composite them with premultiplied over into an offscreen
// target; optionally the proxy preview (translucent, sculpted) and the centerlines on top.
// The class keeps GL resources and proxy previews between frames (turntables, the app);
// renderPainting() is the one-off form. Proxy previews are built from the fields the
// caller attached to the scene (attachProxyFields); the renderer reads no file.

#include <functional>
#include <memory>
#include <future>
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
  std::optional<SplatOrder> splatOrder;        // which way C shifts the splats; empty: the painting's
  bool showStrokes = true;
  bool showProxies = false;                    // translucent, sculpted proxy preview over the painting
  bool showCenterlines = false;                // stroke centerlines over everything
  Vec4 proxyColor = Vec4(0.55, 0.62, 0.75, 0.4);  // straight RGB and opacity of the preview
  // Drawn over everything else, also when showProxies is off; nothing for an unknown or
  // hidden proxy.
  std::optional<LevelPreview> levelPreview;
  Vec4 levelPreviewColor = Vec4(0.95, 0.55, 0.15, 0.35);  // straight RGB and opacity
  SplatSortAlgorithm sort = kDefaultSplatSort;
  // Keep the frame's splats and working storage for the next frame (faster frames), or free
  // each as soon as its step is done (one still of a huge painting: a lower peak).
  bool keepFrameMemory = true;
  // Called once the frame's splats are made, before they are sorted and drawn. A one-frame
  // render of a huge painting frees the scene's strokes there (the renderer reads them again
  // only for the centerlines, the bounds of the overlays and the next frame).
  std::function<void()> onSplatsMade;

  // Whether something drawn after the splats reads the scene's strokes: the overlays (their
  // bounds) and the centerlines.
  bool overlaysReadStrokes() const { return showProxies || showCenterlines || levelPreview.has_value(); }
};

struct FrameTimings {
  double generateSeconds = 0.0;   // splat generation (CPU)
  double sortSeconds = 0.0;       // back-to-front sort (CPU)
  double drawSeconds = 0.0;       // gather + upload + draw, until glFinish returns
  double binSeconds = 0.0;        // of drawSeconds, the tile compositor's CPU binning (0 for other primitives)
  double overlaySeconds = 0.0;    // proxy and level previews (built when changed) and centerlines
  double readbackSeconds = 0.0;   // glReadPixels into the image
  std::size_t splats = 0;
  double depthOffset = 0.0;       // the C used
  SplatOrder splatOrder = kDefaultSplatOrder;  // and the order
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
  // beyond the implementation, GL failure).
  RgbaImage render(const Camera& camera, const RenderOptions& options, FrameTimings* timings = nullptr);
  // The same frame left in target() (bottom row first, as GL keeps it) without reading it
  // back: a window copies it on the GPU (readbackSeconds stays 0).
  void renderToTarget(const Camera& camera, const RenderOptions& options, FrameTimings* timings = nullptr);
  // The target of the last frame; null before the first.
  const RenderTarget* target() const { return target_.get(); }

  // The scene's strokes or proxies changed (the caller edits the scene in place): the next
  // render draws them. Proxy previews are rebuilt only for proxies whose field or sculpts
  // changed; the rest are kept.
  void sceneChanged();

  // Builds the (sculpted) preview mesh of every proxy with an attached field
  // (RenderScene::proxyFields) that does not have an up-to-date one. Called by render()
  // when proxies are shown.
  void prepareProxies();
  const std::vector<ProxyPreviewInfo>& proxyPreviews() const { return previews_; }
  // The app: build sculpted proxy previews on another thread, from a copy of the field, and
  // draw each proxy's previous preview (or none) until its new one is ready, so a sculpt on
  // a heavily sculpted proxy does not stall the frame. Off by default (one render, complete).
  void setBackgroundProxyPreviews(bool on);
  // A background build is running: renders show the old preview; render again to pick it up.
  bool proxyPreviewsPending() const;
  // A background build has finished: the next render shows it (the app redraws then).
  bool proxyPreviewReady() const;
  // Waits for the background builds; the next render shows them.
  void waitForProxyPreviews();
  // The level preview mesh of `preview.proxy` at `preview.level`, built on first use and
  // kept until another proxy or level is asked for or the proxy's field changes. nullptr
  // for a proxy without an attached field.
  const PreviewMesh* levelPreviewMesh(const LevelPreview& preview);
  // How many meshes were built: the level preview once per proxy, level and field; the
  // proxy preview once per proxy and field. Not per frame.
  std::size_t levelPreviewBuilds() const { return levelPreviewBuilds_; }
  std::size_t proxyPreviewBuilds() const { return proxyPreviewBuilds_; }
  const SplatRenderer& splatRenderer() const { return *splats_; }

 private:
  // What a preview mesh was built from: the field object and its sculpt revision.
  struct FieldKey {
    const ProxyField* field = nullptr;
    std::uint64_t revision = 0;
    bool operator==(const FieldKey&) const = default;
  };
  static FieldKey keyOf(const RenderProxy& proxy);

  GlContext& context_;
  const RenderScene& scene_;
  std::unique_ptr<SplatGenerator> generator_;  // scratch kept between frames
  std::unique_ptr<SplatList> frameSplats_;
  std::unique_ptr<SplatRenderer> splats_;
  std::unique_ptr<ProxyMeshRenderer> proxies_;
  std::unique_ptr<CenterlineRenderer> centerlines_;
  std::unique_ptr<RenderTarget> target_;

  // One proxy's preview: kept while its field and sculpts stay the same.
  struct CachedPreview {
    std::string name;
    FieldKey key;
    std::shared_ptr<const ProxyField> field;  // held so the key's pointer stays unique
    PreviewMesh mesh;
    ProxyPreviewInfo info;
  };
  // The preview of `field`, recorded as built for `keyField` at `key`. Reads only `field`.
  static CachedPreview buildPreview(const std::string& name, FieldKey key, std::shared_ptr<const ProxyField> keyField,
                                    const ProxyField& field);
  struct PendingPreview {
    std::string name;
    FieldKey key;
    std::future<CachedPreview> result;
  };
  std::vector<CachedPreview> cachedPreviews_;  // in the scene's proxy order
  std::vector<PendingPreview> pendingPreviews_;
  std::vector<std::future<CachedPreview>> retiredPreviews_;  // builds for fields since changed, until done
  bool backgroundPreviews_ = false;
  std::vector<ProxyPreviewInfo> previews_;
  Aabb proxyBounds_;
  bool proxiesPrepared_ = false;
  std::size_t proxyPreviewBuilds_ = 0;

  std::unique_ptr<ProxyMeshRenderer> levelMesh_;   // holds the one mesh of levelKey_
  std::optional<LevelPreview> levelKey_;
  FieldKey levelFieldKey_;
  std::shared_ptr<const ProxyField> levelField_;
  PreviewMesh levelPreview_;
  Aabb levelBounds_;
  std::size_t levelPreviewBuilds_ = 0;
};

// Renders one image of `scene` through `camera` in a fresh headless context (auto backend).
RgbaImage renderPainting(const RenderScene& scene, const Camera& camera, const RenderOptions& options);

}  // namespace overcoat
