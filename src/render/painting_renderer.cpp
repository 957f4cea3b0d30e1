#include "render/painting_renderer.h"

#include <chrono>

#include "field/proxy_field.h"
#include "mesh/mesh_import.h"
#include "mesh/mesh_validation.h"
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
}

PaintingRenderer::~PaintingRenderer() = default;

void PaintingRenderer::prepareProxies() {
  if (proxiesPrepared_) return;
  context_.makeCurrent();
  if (!proxies_) proxies_ = std::make_unique<ProxyMeshRenderer>(context_.gl());
  for (const ScriptProxy& proxy : scene_.proxies) {
    if (!proxy.visible) continue;  // hidden in the painting: it still holds strokes, but is not previewed
    MeshImportOptions import;
    import.worldFromMesh = proxy.worldFromMesh;
    TriangleMesh mesh = importMesh(proxy.path, import);
    prepareProxyMesh(mesh);
    ProxyPreviewInfo info;
    info.name = proxy.name;
    info.baseTriangles = mesh.triangles.size();
    ProxyField field(mesh);
    for (const PaintingSculpt& s : scene_.sculpts) {
      if (s.proxy != proxy.name) continue;
      field.addSculpt(SculptStroke{s.pointsWorld, s.radius, s.amplitude});
      ++info.sculpts;
    }
    const PreviewMesh preview = sculptedPreviewMesh(mesh, field, {}, &info.sculpted);
    info.previewTriangles = preview.triangles.size();
    for (const Vec3& p : preview.positionsWorld) proxyBounds_.extend(p);
    proxies_->add(preview);
    previews_.push_back(info);
  }
  proxiesPrepared_ = true;
}

RgbaImage PaintingRenderer::render(const Camera& camera, const RenderOptions& options, FrameTimings* timings) {
  camera.validate("camera");
  context_.makeCurrent();
  const GlFunctions& gl = context_.gl();
  FrameTimings t;
  if (options.showProxies) prepareProxies();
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
    generatorOptions.depthOffset = options.depthOffset ? *options.depthOffset : defaultDepthOffset(scene_.strokes);
    t.depthOffset = generatorOptions.depthOffset;
    auto t0 = std::chrono::steady_clock::now();
    generator_->generate(scene_.strokes, camera, generatorOptions, *frameSplats_);
    t.generateSeconds = secondsSince(t0);
    t0 = std::chrono::steady_clock::now();
    const std::vector<std::uint32_t> order = backToFrontOrder(frameSplats_->depthKeys, options.sort);
    t.sortSeconds = secondsSince(t0);
    t0 = std::chrono::steady_clock::now();
    splats_->draw(*frameSplats_, order, camera.widthPixels, camera.heightPixels);
    gl.Finish();
    t.drawSeconds = secondsSince(t0);
    t.splats = frameSplats_->size();
  }

  if (options.showProxies || options.showCenterlines) {
    Aabb bounds = scene_.contentBounds();
    if (options.showProxies) bounds.extend(proxyBounds_);
    double nearDepth = 0.0, farDepth = 0.0;
    if (depthRange(camera, bounds, nearDepth, farDepth)) {
      const Eigen::Matrix4d clipFromWorld = camera.clipFromWorld(nearDepth, farDepth);
      if (options.showProxies) proxies_->draw(camera, clipFromWorld, options.proxyColor);
      if (options.showCenterlines) {
        if (!centerlines_) centerlines_ = std::make_unique<CenterlineRenderer>(gl, scene_.strokes);
        centerlines_->draw(clipFromWorld);
      }
    }
  }

  const auto t0 = std::chrono::steady_clock::now();
  RgbaImage image = target_->readPixels();
  t.readbackSeconds = secondsSince(t0);
  if (timings) *timings = t;
  return image;
}

RgbaImage renderPainting(const RenderScene& scene, const Camera& camera, const RenderOptions& options) {
  std::unique_ptr<GlContext> context = createHeadlessContext();
  PaintingRenderer renderer(*context, scene);
  return renderer.render(camera, options);
}

}  // namespace overcoat
