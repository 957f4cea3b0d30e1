#include "render/painting_renderer.h"

#include <algorithm>
#include <chrono>
#include <future>

#include "field/proxy_field.h"
#include "render/centerline_renderer.h"
#include "render/gl_error.h"
#include "render/proxy_mesh_renderer.h"
#include "render/render_target.h"
#include "render/splat_generator.h"
#include "render/splat_renderer.h"

namespace overcoat {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Depth range [near, far] covering `bounds` in front of the camera; false when nothing is.
bool depthRange(const Camera& camera, const Aabb& bounds, double& nearDepth, double& farDepth) {
  if (bounds.empty()) return false;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) ? bounds.hi.x() : bounds.lo.x(), (k & 2) ? bounds.hi.y() : bounds.lo.y(),
                      (k & 4) ? bounds.hi.z() : bounds.lo.z());
    const double d = camera.viewDepth(corner);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  const double pad = 0.01 * std::max(hi - lo, 1e-6);
  farDepth = hi + pad;
  if (camera.projection == Projection::Perspective) {
    if (!(farDepth > 0.0)) return false;
    nearDepth = std::max(lo - pad, farDepth * 1e-4);
  } else {
    nearDepth = lo - pad;
  }
  return farDepth > nearDepth;
}

}  // namespace

PaintingRenderer::PaintingRenderer(GlContext& context, const RenderScene& scene, const SplatRendererOptions& splatOptions)
    : context_(context),
      scene_(scene),
      generator_(std::make_unique<SplatGenerator>()),
      frameSplats_(std::make_unique<SplatList>()) {
  context_.makeCurrent();
  splats_ = std::make_unique<SplatRenderer>(context_.gl(), splatOptions);
  splats_->setBrushTips(scene_.brushTips);
}

PaintingRenderer::~PaintingRenderer() = default;

PaintingRenderer::FieldKey PaintingRenderer::keyOf(const RenderProxy& proxy) {
  return {proxy.field.get(), proxy.field ? proxy.field->revision() : 0};
}

void PaintingRenderer::sceneChanged() {
  proxiesPrepared_ = false;  // re-checked against the fields on the next render with proxies
  centerlines_.reset();
  context_.makeCurrent();
  splats_->setBrushTips(scene_.brushTips);  // uploads only when the images changed
}

PaintingRenderer::CachedPreview PaintingRenderer::buildPreview(const std::string& name, FieldKey key,
                                                              std::shared_ptr<const ProxyField> keyField,
                                                              const ProxyField& field) {
  CachedPreview c;
  c.name = name;
  c.key = key;
  c.field = std::move(keyField);
  const TriangleMesh& mesh = field.meshDistance().mesh();
  c.info.name = name;
  c.info.baseTriangles = mesh.triangles.size();
  c.info.sculpts = field.sculpts().size();
  c.mesh = sculptedPreviewMesh(mesh, field, {}, &c.info.sculpted);
  c.info.previewTriangles = c.mesh.triangles.size();
  return c;
}

void PaintingRenderer::setBackgroundProxyPreviews(bool on) { backgroundPreviews_ = on; }

bool PaintingRenderer::proxyPreviewsPending() const { return !pendingPreviews_.empty(); }

bool PaintingRenderer::proxyPreviewReady() const {
  return std::any_of(pendingPreviews_.begin(), pendingPreviews_.end(), [](const PendingPreview& p) {
    return p.result.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  });
}

void PaintingRenderer::waitForProxyPreviews() {
  for (PendingPreview& p : pendingPreviews_) p.result.wait();
  proxiesPrepared_ = false;
}

void PaintingRenderer::prepareProxies() {
  if (proxiesPrepared_) return;
  context_.makeCurrent();
  std::vector<CachedPreview> next;
  bool rebuilt = false, waiting = false;
  for (const RenderProxy& proxy : scene_.proxyFields) {
    if (!proxy.field) continue;
    const FieldKey key = keyOf(proxy);
    auto kept = std::find_if(cachedPreviews_.begin(), cachedPreviews_.end(),
                             [&](const CachedPreview& c) { return c.name == proxy.name && c.key == key; });
    if (kept != cachedPreviews_.end()) {
      next.push_back(std::move(*kept));
      cachedPreviews_.erase(kept);
      continue;
    }
    if (!backgroundPreviews_) {
      next.push_back(buildPreview(proxy.name, key, proxy.field, *proxy.field));
      ++proxyPreviewBuilds_;
      rebuilt = true;
      continue;
    }
    // In the background: on a copy of the field (the live one gains sculpts while the copy
    // is meshed), drawing the proxy's previous preview, if any, until the new one is ready.
    auto pending = std::find_if(pendingPreviews_.begin(), pendingPreviews_.end(),
                                [&](const PendingPreview& p) { return p.name == proxy.name && p.key == key; });
    if (pending == pendingPreviews_.end()) {
      // Copied here, where the live field is not changing; the copy's distance structure is
      // built in the task, off this thread.
      PendingPreview p{proxy.name, key, {}};
      p.result = std::async(std::launch::async, [name = proxy.name, key, keyField = proxy.field,
                                                 mesh = proxy.field->meshDistance().mesh(),
                                                 sculpts = proxy.field->sculpts()]() mutable {
        ProxyField snapshot(std::move(mesh));
        for (SculptStroke& s : sculpts) snapshot.addSculpt(std::move(s));
        return buildPreview(name, key, keyField, snapshot);
      });
      pendingPreviews_.push_back(std::move(p));
      pending = std::prev(pendingPreviews_.end());
    }
    if (pending->result.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      next.push_back(pending->result.get());
      pendingPreviews_.erase(pending);
      ++proxyPreviewBuilds_;
      rebuilt = true;
      continue;
    }
    waiting = true;
    auto stale = std::find_if(cachedPreviews_.begin(), cachedPreviews_.end(),
                              [&](const CachedPreview& c) { return c.name == proxy.name; });
    if (stale != cachedPreviews_.end()) {
      next.push_back(std::move(*stale));
      cachedPreviews_.erase(stale);
    }
  }
  // Builds for fields the scene no longer has are retired: a future of std::async waits in
  // its destructor, so each is kept until it has finished rather than dropped here.
  for (auto it = pendingPreviews_.begin(); it != pendingPreviews_.end();) {
    const bool current = std::any_of(scene_.proxyFields.begin(), scene_.proxyFields.end(),
                                     [&](const RenderProxy& r) { return r.name == it->name && keyOf(r) == it->key; });
    if (current) {
      ++it;
      continue;
    }
    retiredPreviews_.push_back(std::move(it->result));
    it = pendingPreviews_.erase(it);
  }
  std::erase_if(retiredPreviews_, [](const std::future<CachedPreview>& f) {
    return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  });
  // Upload again when anything was built or dropped; a kept mesh costs one copy to the GPU.
  if (rebuilt || !cachedPreviews_.empty() || !proxies_ || proxies_->size() != next.size()) {
    if (!proxies_) proxies_ = std::make_unique<ProxyMeshRenderer>(context_.gl());
    proxies_->clear();
    proxyBounds_ = Aabb{};
    previews_.clear();
    for (const CachedPreview& c : next) {
      for (const Vec3& p : c.mesh.positionsWorld) proxyBounds_.extend(p);
      proxies_->add(c.mesh);
      previews_.push_back(c.info);
    }
  }
  cachedPreviews_ = std::move(next);
  proxiesPrepared_ = !waiting;  // while a build runs, every render looks again
}

const PreviewMesh* PaintingRenderer::levelPreviewMesh(const LevelPreview& preview) {
  const RenderProxy* proxy = scene_.findProxyField(preview.proxy);
  const FieldKey key = proxy ? keyOf(*proxy) : FieldKey{};
  if (levelKey_ && *levelKey_ == preview && levelFieldKey_ == key)
    return levelPreview_.triangles.empty() ? nullptr : &levelPreview_;
  context_.makeCurrent();
  levelPreview_ = PreviewMesh{};
  levelBounds_ = Aabb{};
  if (levelMesh_) levelMesh_->clear();
  levelKey_ = preview;
  levelFieldKey_ = key;
  levelField_ = proxy ? proxy->field : nullptr;
  if (!levelField_) return nullptr;
  try {
    SculptedPreviewOptions options;
    options.level = preview.level;
    levelPreview_ = sculptedPreviewMesh(levelField_->meshDistance().mesh(), *levelField_, options);
    if (!levelMesh_) levelMesh_ = std::make_unique<ProxyMeshRenderer>(context_.gl());
    levelMesh_->add(levelPreview_);
  } catch (...) {
    levelKey_.reset();  // try again next time rather than caching the failure
    levelPreview_ = PreviewMesh{};
    throw;
  }
  ++levelPreviewBuilds_;
  for (const Vec3& p : levelPreview_.positionsWorld) levelBounds_.extend(p);
  return &levelPreview_;
}

RgbaImage PaintingRenderer::render(const Camera& camera, const RenderOptions& options, FrameTimings* timings) {
  FrameTimings t;
  renderToTarget(camera, options, &t);
  const auto t0 = std::chrono::steady_clock::now();
  RgbaImage image = target_->readPixels();
  t.readbackSeconds = secondsSince(t0);
  if (timings) *timings = t;
  return image;
}

void PaintingRenderer::renderToTarget(const Camera& camera, const RenderOptions& options, FrameTimings* timings) {
  camera.validate("camera");
  context_.makeCurrent();
  const GlFunctions& gl = context_.gl();
  FrameTimings t;
  if (options.showProxies) prepareProxies();
  const bool showLevel = options.levelPreview && levelPreviewMesh(*options.levelPreview) != nullptr;
  if (!target_ || target_->width() != camera.widthPixels || target_->height() != camera.heightPixels) {
    target_.reset();  // free the old one before allocating the new size
    target_ = std::make_unique<RenderTarget>(gl, camera.widthPixels, camera.heightPixels);
  }
  target_->bind();
  const Vec4& bg = options.background;
  gl.ClearColor(float(bg[0] * bg[3]), float(bg[1] * bg[3]), float(bg[2] * bg[3]), float(bg[3]));  // premultiplied
  gl.ClearDepth(1.0);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  if (options.showStrokes) {
    SplatGeneratorOptions generatorOptions;
    generatorOptions.depthOffset = options.depthOffset ? *options.depthOffset : scene_.depthOffsetWorld;
    generatorOptions.order = options.splatOrder ? *options.splatOrder : scene_.splatOrder;
    t.depthOffset = generatorOptions.depthOffset;
    t.splatOrder = generatorOptions.order;
    auto t0 = std::chrono::steady_clock::now();
    generator_->generate(scene_.strokes, camera, generatorOptions, *frameSplats_);
    t.generateSeconds = secondsSince(t0);
    if (!options.keepFrameMemory) generator_->releaseWorkingMemory();
    if (options.onSplatsMade) options.onSplatsMade();
    t0 = std::chrono::steady_clock::now();
    const std::vector<std::uint32_t> order = backToFrontOrder(frameSplats_->depthKeys, options.sort);
    t.sortSeconds = secondsSince(t0);
    t0 = std::chrono::steady_clock::now();
    splats_->setKeepWorkingMemory(options.keepFrameMemory);
    splats_->draw(*frameSplats_, order, camera.widthPixels, camera.heightPixels);
    gl.Finish();
    t.drawSeconds = secondsSince(t0);
    t.binSeconds = splats_->lastBinSeconds();
    t.splats = frameSplats_->size();
    if (!options.keepFrameMemory) *frameSplats_ = SplatList();
  }

  const auto overlayStart = std::chrono::steady_clock::now();
  if (options.showProxies || options.showCenterlines || showLevel) {
    Aabb bounds = scene_.contentBounds();
    if (options.showProxies) bounds.extend(proxyBounds_);
    if (showLevel) bounds.extend(levelBounds_);
    double nearDepth = 0.0, farDepth = 0.0;
    if (depthRange(camera, bounds, nearDepth, farDepth)) {
      const Eigen::Matrix4d clipFromWorld = camera.clipFromWorld(nearDepth, farDepth);
      if (options.showProxies) proxies_->draw(camera, clipFromWorld, options.proxyColor);
      if (showLevel) levelMesh_->draw(camera, clipFromWorld, options.levelPreviewColor);
      if (options.showCenterlines) {
        if (!centerlines_) centerlines_ = std::make_unique<CenterlineRenderer>(gl, scene_.strokes);
        centerlines_->draw(clipFromWorld);
      }
    }
  }

  gl.Finish();  // the overlays too, so a caller's next step (readback, copy) times only itself
  t.overlaySeconds = secondsSince(overlayStart);
  if (timings) *timings = t;
}

RgbaImage renderPainting(const RenderScene& scene, const Camera& camera, const RenderOptions& options) {
  std::unique_ptr<GlContext> context = createHeadlessContext();
  PaintingRenderer renderer(*context, scene);
  return renderer.render(camera, options);
}

}  // namespace overcoat
