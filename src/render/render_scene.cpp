#include "render/render_scene.h"

#include <climits>
#include <filesystem>
#include <map>
#include <type_traits>

#include "paint/document_canvas.h"
#include "render/brush_shape.h"
#include "render/brush_tip_image.h"
#include "util/error.h"

namespace overcoat {

const ScriptCamera* RenderScene::findCamera(const std::string& name) const {
  for (const ScriptCamera& c : cameras)
    if (c.name == name) return &c;
  return nullptr;
}

std::string RenderScene::cameraNames() const {
  std::string names;
  for (const ScriptCamera& c : cameras) names += (names.empty() ? "" : ", ") + c.name;
  return names.empty() ? "none" : names;
}

Aabb RenderScene::contentBounds() const {
  Aabb b;
  for (const RenderStroke& s : strokes)
    for (const Vec3& p : s.pointsWorld) b.extend(p);
  for (const PaintingSculpt& s : sculpts)
    for (const Vec3& p : s.pointsWorld) b.extend(p);
  return b;
}

const RenderProxy* RenderScene::findProxyField(const std::string& name) const {
  for (const RenderProxy& p : proxyFields)
    if (p.name == name) return &p;
  return nullptr;
}

void attachProxyFields(RenderScene& scene, const DocumentCanvas& canvas, bool requireAll) {
  scene.proxyFields.clear();
  for (const ScriptProxy& proxy : scene.proxies) {
    if (!proxy.visible) continue;  // hidden: it still holds strokes, but is not previewed
    if (requireAll) canvas.rethrowError(proxy.name);
    if (std::shared_ptr<const ProxyField> field = canvas.sharedExactField(proxy.name))
      scene.proxyFields.push_back({proxy.name, std::move(field)});
  }
}

void attachPaintingProxies(RenderScene& scene, const Painting& painting) {
  attachProxyFields(scene, *canvasOfPainting(painting), true);
}

namespace {

std::string at(const char* array, std::size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

// The diameter at a point for the brush's pressureToWidth k (paint/brush.h), world units.
// A painting stores widthStored = W * pressure (W = width_px * world size of a pixel), which
// is k = 1; the brush asks for W * (1 + k (pressure - 1)) = widthStored * ((1 - k) / pressure + k).
// At k = 1 this is widthStored exactly. Where the pressure is about 0 the stored width
// holds no W, so W comes from the stroke's camera (`fullWidthWorld`), as the embedder made it.
double widthForPressureSetting(double widthStored, double pressure, double k, double fullWidthWorld) {
  if (pressure > 1e-6) return widthStored * ((1.0 - k) / pressure + k);
  return k * widthStored + (1.0 - k) * fullWidthWorld;
}

// A painted stroke as the splat generator takes it. The brush's alpha is the stroke's
// opacity (paint/brush.h: "a is the opacity"), so the colour is kept opaque and the alpha
// goes to `opacity` once, never squared. The brush's pressure settings: the width is
// rescaled here (widthForPressureSetting), so the splat generator's pressureToWidth stays 0;
// pressureToOpacity is the generator's own.
// A copy of v, or v moved out where it may be changed.
template <typename V>
std::remove_const_t<V> moveOrCopy(V& v) {
  if constexpr (std::is_const_v<V>) return v;
  else return std::move(v);
}

// The stroke's per-point arrays are copied from a const stroke, and moved out of one that
// is not.
template <typename Stroke>
RenderStroke renderStroke(Stroke& s, const Camera* camera, const std::string& file, std::size_t index) {
  RenderStroke r;
  if (s.seq > static_cast<std::size_t>(INT_MAX))
    throw FormatError(file, at("strokes", index) + ".seq",
                      "sequence number " + std::to_string(s.seq) + " is beyond the renderer's range (" +
                          std::to_string(INT_MAX) + ")");
  r.seq = static_cast<int>(s.seq);
  const std::optional<BrushShape> shape = parseBrushShape(s.brush.shape);
  if (!shape)
    throw FormatError(file, at("strokes", index) + ".brush.shape",
                      "the renderer has no brush shape '" + s.brush.shape + "'");
  r.widthWorld = moveOrCopy(s.widthWorld);
  if (s.brush.pressureToWidth != 1.0)
    for (std::size_t i = 0; i < r.widthWorld.size() && i < s.pressure.size(); ++i) {
      const double full = camera ? s.brush.widthPixels * camera->worldPerPixel(s.pointsWorld[i]) : 0.0;
      r.widthWorld[i] = widthForPressureSetting(r.widthWorld[i], s.pressure[i], s.brush.pressureToWidth, full);
    }
  r.pointsWorld = moveOrCopy(s.pointsWorld);
  r.raysWorld = moveOrCopy(s.rays);
  r.pressure = moveOrCopy(s.pressure);
  r.brush.pressureToWidth = 0.0;
  r.brush.pressureToOpacity = s.brush.pressureToOpacity;
  r.color = Vec4(s.brush.color[0], s.brush.color[1], s.brush.color[2], 1.0);
  r.opacity = s.brush.color[3];
  r.brush.shape = *shape;
  return r;
}

std::filesystem::file_time_type modificationTime(const std::string& path) {
  std::error_code ec;
  const auto t = std::filesystem::last_write_time(path, ec);
  return ec ? std::filesystem::file_time_type::min() : t;
}

// A tip the previous scene read from the same file, unchanged since (`time`), is taken from it.
BrushTexture readTip(const std::string& path, std::filesystem::file_time_type time, const RenderScene* previous) {
  if (previous && time != std::filesystem::file_time_type::min())
    for (std::size_t k = 0; k < previous->brushTipFiles.size(); ++k)
      if (previous->brushTipFiles[k] == path && previous->brushTipTimes[k] == time) return previous->brushTips[k];
  return loadBrushTip(path, kBrushTipTexturePixels);
}

// P is Painting (its strokes' arrays are moved out) or const Painting (copied).
template <typename P>
RenderScene sceneOf(P& painting, const std::string& file, bool allowMissingTips, const RenderScene* previous) {
  RenderScene scene;
  scene.sourcePath = file;
  scene.cameras = painting.input.cameras;
  for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
    const Camera& c = scene.cameras[i].camera;
    for (const auto& [key, pixels] : {std::pair{"width", c.widthPixels}, std::pair{"height", c.heightPixels}})
      if (pixels > kMaxImageSidePixels)
        throw FormatError(file, at("cameras", i) + "." + key,
                          std::to_string(pixels) + " pixels is more than the renderer draws (at most " +
                              std::to_string(kMaxImageSidePixels) + " pixels a side)");
  }
  scene.strokes.reserve(painting.strokes.size());
  std::map<std::string, int> tipOfFile;  // -1: could not be read
  for (std::size_t i = 0; i < painting.strokes.size(); ++i) {
    auto& stroke = painting.strokes[i];
    const ScriptCamera* camera = painting.input.findCamera(stroke.camera);
    scene.strokes.push_back(renderStroke(stroke, camera ? &camera->camera : nullptr, file, i));
    if (stroke.brush.tip.empty()) continue;
    auto [it, added] = tipOfFile.try_emplace(stroke.brush.tip, -1);
    if (added) {
      const std::string where = at("strokes", i) + ".brush.tip";
      try {
        if (scene.brushTips.size() == static_cast<std::size_t>(kMaxBrushTips))
          throw FormatError(stroke.brush.tip, "", "more than " + std::to_string(kMaxBrushTips) +
                                                     " brush tip images in one painting");  // wrapped as the loader's
        const std::filesystem::file_time_type time = modificationTime(stroke.brush.tip);  // before reading it
        scene.brushTips.push_back(readTip(stroke.brush.tip, time, previous));
        scene.brushTipFiles.push_back(stroke.brush.tip);
        scene.brushTipTimes.push_back(time);
        it->second = static_cast<int>(scene.brushTips.size()) - 1;
      } catch (const Error& e) {
        if (!allowMissingTips) throw FormatError(file, where, e.what());
        scene.brushTipErrors.push_back(e.what());
      }
    }
    scene.strokes.back().brush.tip = it->second;
  }
  scene.proxies = painting.input.proxies;
  scene.sculpts = painting.sculpts;
  scene.depthOffsetWorld = painting.settings.depthOffsetWorld;
  scene.splatOrder = painting.settings.splatOrder;
  return scene;
}

}  // namespace

RenderScene renderSceneFromPainting(const Painting& painting, const std::string& file, bool allowMissingTips,
                                    const RenderScene* previous) {
  return sceneOf(painting, file, allowMissingTips, previous);
}

RenderScene renderSceneFromPainting(Painting&& painting, const std::string& file, bool allowMissingTips,
                                    const RenderScene* previous) {
  return sceneOf(painting, file, allowMissingTips, previous);
}

RenderScene loadRenderScene(const std::string& path) { return renderSceneFromPainting(loadPainting(path), path); }

RenderScene parseRenderScene(const nlohmann::json& json, const std::string& file, const std::string& folder) {
  return renderSceneFromPainting(parsePainting(json, file, folder), file);
}

}  // namespace overcoat
