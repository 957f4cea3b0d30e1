#include "render/splat_generator.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "geometry/aabb.h"
#include "render/camera_projector.h"

namespace overcoat {
namespace {

// A stroke point ready for stamping: on the image, with everything that is interpolated.
struct Node {
  Eigen::Vector2d sPixels;
  double depthView = 1.0;   // view depth, world units (> 0 in a perspective view)
  double keyDepth = 1.0;    // depth in the view that orders the splats (eq. 10's key); usually depthView
  double width = 0.0;       // world units (projected strokes) or pixels (screen strokes)
  double pressure = 1.0;
  Vec4 color = Vec4::Zero();
  Vec3 ray = Vec3::Zero();  // embedding direction, unit (projected strokes only)
};

// What is the same for every splat of one stroke.
struct StrokeFrame {
  bool perspective = false;
  bool screenSpace = false;       // width is already pixels, key is fixed
  const CameraProjector* projector = nullptr;
  Vec3 forward = Vec3::UnitZ();
  double orderShift = 0.0;        // C * seq, world units
  bool shiftAlongView = false;    // SplatOrder::ViewAxis
  float fixedKey = 0.0f;
  std::uint32_t strokeIndex = 0;  // in the generator's input
  double opacity = 1.0;
  BrushSettings brush;
  double minDiameter = 1.0;
  bool cull = true;
  double widthPixels = 0.0, heightPixels = 0.0;
};

std::uint16_t unorm16(double v) {
  return static_cast<std::uint16_t>(std::clamp(v, 0.0, 1.0) * 65535.0 + 0.5);
}

class StrokeStamper {
 public:
  StrokeStamper(const StrokeFrame& frame, SplatList& out) : f_(frame), out_(out) {}

  // Stamps the polyline through `nodes` (all in front of the camera).
  void stamp(const std::vector<Node>& nodes) {
    if (nodes.empty()) return;
    diameters_.resize(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
      diameters_[i] = std::max(diameterAt(nodes[i].width, nodes[i].pressure, nodes[i].depthView), f_.minDiameter);

    double next = 0.0;            // distance from this segment's start to the next splat, pixels
    double sinceLast = std::numeric_limits<double>::infinity();
    double lastSpacing = 0.0;
    bool any = false;
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
      const Node& a = nodes[k];
      const Node& b = nodes[k + 1];
      const double length = (b.sPixels - a.sPixels).norm();
      if (!(length > 1e-9)) continue;
      // Skip the parts of the segment no splat of it can reach the image from. The margin
      // is this segment's own largest radius (a segment clipped at the near plane may end
      // in a huge splat; it must not keep every other segment of the stroke alive).
      const double margin = 0.5 * std::max(diameters_[k], diameters_[k + 1]) + 1.0;
      double uEnter = 0.0, uLeave = 1.0;
      if (f_.cull && !clipToImage(a.sPixels, b.sPixels, margin, uEnter, uLeave)) {
        next = std::max(next - length, 0.0);
        sinceLast += length;
        continue;
      }
      next = std::max(next, uEnter * length);
      const double angle = std::atan2(b.sPixels.y() - a.sPixels.y(), b.sPixels.x() - a.sPixels.x());
      double lastAt = -1.0;
      while (next <= uLeave * length) {
        const double spacing = emit(a, b, next / length, angle);
        lastSpacing = spacing;
        lastAt = next;
        next += spacing;
        any = true;
      }
      sinceLast = lastAt >= 0.0 ? length - lastAt : sinceLast + length;
      next -= length;
    }
    const Node& end = nodes.back();
    // A dab (one point or no length), or the end cap when the last splat fell short of it.
    if (!any) {
      emitNode(end, nodes.size() > 1 ? angleOfLast(nodes) : 0.0, /*single=*/true);
    } else if (sinceLast > 0.5 * lastSpacing) {
      emitNode(end, angleOfLast(nodes), /*single=*/false);
    }
  }

 private:
  double diameterAt(double width, double pressure, double depthView) const {
    const double pressureScale = 1.0 + f_.brush.pressureToWidth * (pressure - 1.0);
    const double d = width * std::max(pressureScale, 0.0);
    return f_.screenSpace ? d : d * f_.projector->pixelsPerWorld(depthView);
  }

  // Whether a splat of this radius at s can touch the image.
  bool touchesImage(const Eigen::Vector2d& s, double radius) const {
    const double dx = std::max({0.0, -s.x(), s.x() - f_.widthPixels});
    const double dy = std::max({0.0, -s.y(), s.y() - f_.heightPixels});
    return dx * dx + dy * dy < radius * radius * 2.0 + 1.0;  // the quad's corner reaches radius * sqrt(2)
  }

  // Liang-Barsky: the part [uEnter, uLeave] of a->b inside the image grown by `margin`.
  static bool clipToImageRect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double margin, double w, double h,
                              double& uEnter, double& uLeave) {
    const Eigen::Vector2d d = b - a;
    const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
    const double q[4] = {a.x() + margin, w + margin - a.x(), a.y() + margin, h + margin - a.y()};
    for (int i = 0; i < 4; ++i) {
      if (p[i] == 0.0) {
        if (q[i] < 0.0) return false;
        continue;
      }
      const double r = q[i] / p[i];
      if (p[i] < 0.0) uEnter = std::max(uEnter, r);
      else uLeave = std::min(uLeave, r);
      if (uEnter > uLeave) return false;
    }
    return true;
  }
  bool clipToImage(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double margin, double& uEnter,
                   double& uLeave) const {
    return clipToImageRect(a, b, margin, f_.widthPixels, f_.heightPixels, uEnter, uLeave);
  }

  static double angleOfLast(const std::vector<Node>& nodes) {
    for (std::size_t k = nodes.size() - 1; k > 0; --k) {
      const Eigen::Vector2d d = nodes[k].sPixels - nodes[k - 1].sPixels;
      if (d.squaredNorm() > 1e-18) return std::atan2(d.y(), d.x());
    }
    return 0.0;
  }

  // Emits the splat at screen fraction u of a->b; returns the spacing to the next one, pixels.
  double emit(const Node& a, const Node& b, double u, double angle) {
    // Perspective-correct: the 3D parameter t whose projection is at fraction u.
    double t = u;
    if (f_.perspective && !f_.screenSpace) t = u * a.depthView / (u * a.depthView + (1.0 - u) * b.depthView);
    Node n;
    n.sPixels = a.sPixels + u * (b.sPixels - a.sPixels);
    n.depthView = a.depthView + t * (b.depthView - a.depthView);
    n.keyDepth = a.keyDepth + t * (b.keyDepth - a.keyDepth);
    n.width = a.width + t * (b.width - a.width);
    n.pressure = a.pressure + t * (b.pressure - a.pressure);
    n.color = a.color + t * (b.color - a.color);
    n.ray = a.ray + t * (b.ray - a.ray);
    return emitNode(n, angle, /*single=*/false);
  }

  double emitNode(const Node& n, double angle, bool single) {
    const double diameter = diameterAt(n.width, n.pressure, n.depthView);
    const double drawn = std::max(diameter, f_.minDiameter);
    const double spacing = std::max(f_.brush.spacing * drawn, 0.05);
    const double coverage = drawn > 0.0 ? diameter / drawn : 0.0;
    const double pressureOpacity = 1.0 + f_.brush.pressureToOpacity * (std::clamp(n.pressure, 0.0, 1.0) - 1.0);
    const double alphaStroke = std::clamp(n.color[3] * f_.opacity * pressureOpacity * coverage, 0.0, 1.0);
    // About drawn / spacing splats overlap each point of the centre line. The pow is the
    // costliest step of a splat, and along most strokes its arguments do not change.
    const double exponent = spacing / drawn;
    if (alphaStroke != lastAlphaStroke_ || exponent != lastExponent_) {
      lastAlphaStroke_ = alphaStroke;
      lastExponent_ = exponent;
      lastAlpha_ = 1.0 - std::pow(1.0 - alphaStroke, exponent);
    }
    const double alpha = single ? alphaStroke : lastAlpha_;
    if (alpha <= 0.0 || (f_.cull && !touchesImage(n.sPixels, 0.5 * drawn))) return spacing;

    SplatInstance s;
    s.xPixels = static_cast<float>(n.sPixels.x());
    s.yPixels = static_cast<float>(n.sPixels.y());
    s.radiusPixels = static_cast<float>(0.5 * drawn);
    s.angleRadians = static_cast<float>(angle);
    for (int c = 0; c < 3; ++c) s.rgbaPremultiplied[c] = unorm16(std::clamp(n.color[c], 0.0, 1.0) * alpha);
    s.rgbaPremultiplied[3] = unorm16(alpha);
    s.brushLayer = f_.brush.tip >= 0 ? static_cast<std::uint32_t>(kBrushShapeCount + f_.brush.tip)
                                     : static_cast<std::uint32_t>(f_.brush.shape);
    s.strokeIndex = f_.strokeIndex;
    float key = f_.fixedKey;
    if (!f_.screenSpace) {
      const double rayNorm = n.ray.norm();
      // The shift's depth component: along the view axis all of it; along the painting ray
      // its cosine with the view axis, which turns with the camera (render.popping).
      const double along = f_.shiftAlongView ? 1.0 : rayNorm > 0.0 ? n.ray.dot(f_.forward) / rayNorm : 0.0;
      key = static_cast<float>(n.keyDepth - f_.orderShift * along);
    }
    out_.splats.push_back(s);
    out_.depthKeys.push_back(key);
    return spacing;
  }

  const StrokeFrame& f_;
  SplatList& out_;
  std::vector<double> diameters_;  // drawn diameter at each node, pixels
  double lastAlphaStroke_ = -1.0, lastExponent_ = -1.0, lastAlpha_ = 0.0;  // memo of the last pow
};

// The stroke's points in front of the camera as runs of nodes: a perspective camera clips
// each segment at a near depth, so a stroke passing behind the eye becomes several runs.
void projectStroke(const RenderStroke& stroke, const CameraProjector& camera, const CameraProjector* keyCamera,
                   bool perspective, double nearDepth, std::vector<std::vector<Node>>& runs) {
  runs.clear();
  const std::size_t n = stroke.size();
  const auto nodeAt = [&](std::size_t i, std::size_t j, double t) {
    Node node;
    const Vec3 p = stroke.pointsWorld[i] + t * (stroke.pointsWorld[j] - stroke.pointsWorld[i]);
    const Eigen::Vector3d s = camera.project(p);
    node.sPixels = s.head<2>();
    node.depthView = s.z();  // orthographic views too: eq. 10 orders by depth in both
    node.keyDepth = keyCamera ? keyCamera->viewDepth(p) : node.depthView;
    node.width = stroke.widthWorld[i] + t * (stroke.widthWorld[j] - stroke.widthWorld[i]);
    node.pressure = stroke.pressure[i] + t * (stroke.pressure[j] - stroke.pressure[i]);
    node.color = stroke.colorAt(i) + t * (stroke.colorAt(j) - stroke.colorAt(i));
    node.ray = stroke.raysWorld[i] + t * (stroke.raysWorld[j] - stroke.raysWorld[i]);
    return node;
  };
  if (!perspective) {
    runs.emplace_back();
    for (std::size_t i = 0; i < n; ++i) runs.back().push_back(nodeAt(i, i, 0.0));
    return;
  }
  std::vector<double> depth(n);
  for (std::size_t i = 0; i < n; ++i) depth[i] = camera.viewDepth(stroke.pointsWorld[i]);
  std::vector<Node>* run = nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    const bool in = depth[i] >= nearDepth;
    if (i > 0) {
      const bool prevIn = depth[i - 1] >= nearDepth;
      if (prevIn != in) {
        const double t = (nearDepth - depth[i - 1]) / (depth[i] - depth[i - 1]);
        if (!run) run = &runs.emplace_back();
        run->push_back(nodeAt(i - 1, i, t));
        if (!in) run = nullptr;
      }
    }
    if (in) {
      if (!run) run = &runs.emplace_back();
      run->push_back(nodeAt(i, i, 0.0));
    }
  }
}

// Runs `generateBlock(first, last, block)` over fixed blocks of strokes in parallel and
// appends the blocks to `out` in order, so the result does not depend on the scheduling.
template <typename GenerateBlock>
void generateInBlocks(std::size_t strokeCount, std::vector<SplatList>& blocks, SplatList& out,
                      GenerateBlock&& generateBlock) {
  constexpr std::size_t kStrokesPerBlock = 64;
  const std::size_t count = (strokeCount + kStrokesPerBlock - 1) / kStrokesPerBlock;
  if (blocks.size() < count) blocks.resize(count);
  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t b) {
    blocks[b].clear();  // keeps its capacity
    generateBlock(b * kStrokesPerBlock, std::min(strokeCount, (b + 1) * kStrokesPerBlock), blocks[b]);
  });
  std::size_t total = 0;
  for (std::size_t b = 0; b < count; ++b) total += blocks[b].size();
  out.clear();
  out.splats.reserve(total);
  out.depthKeys.reserve(total);
  // One copy each (a resize would clear the memory first).
  for (std::size_t b = 0; b < count; ++b) {
    out.splats.insert(out.splats.end(), blocks[b].splats.begin(), blocks[b].splats.end());
    out.depthKeys.insert(out.depthKeys.end(), blocks[b].depthKeys.begin(), blocks[b].depthKeys.end());
  }
}

}  // namespace

SplatList generateSplats(const std::vector<RenderStroke>& strokes, const Camera& camera,
                         const SplatGeneratorOptions& options) {
  SplatGenerator generator;
  SplatList out;
  generator.generate(strokes, camera, options, out);
  return out;
}

void SplatGenerator::generate(const std::vector<RenderStroke>& strokes, const Camera& camera,
                              const SplatGeneratorOptions& options, SplatList& result) {
  const bool perspective = camera.projection == Projection::Perspective;
  // A near depth relative to the content keeps clipped ends finite without cutting strokes
  // that are merely close.
  Aabb bounds;
  for (const RenderStroke& s : strokes)
    for (const Vec3& p : s.pointsWorld) bounds.extend(p);
  const double nearDepth = std::max(1e-6, 1e-5 * (bounds.empty() ? 1.0 : bounds.diagonal()));
  const CameraProjector projector(camera);
  const std::optional<CameraProjector> keyProjector =
      options.keyCamera ? std::optional<CameraProjector>(*options.keyCamera) : std::nullopt;
  const Vec3 forward = keyProjector ? keyProjector->forward() : projector.forward();
  generateInBlocks(strokes.size(), blocks_, result, [&](std::size_t first, std::size_t last, SplatList& out) {
    std::vector<std::vector<Node>> runs;
    for (std::size_t i = first; i < last; ++i) {
      const RenderStroke& stroke = strokes[i];
      StrokeFrame frame;
      frame.perspective = perspective;
      frame.projector = &projector;
      frame.forward = forward;
      frame.orderShift = options.depthOffset * stroke.seq;
      frame.shiftAlongView = options.order == SplatOrder::ViewAxis;
      frame.strokeIndex = static_cast<std::uint32_t>(i);
      frame.opacity = stroke.opacity;
      frame.brush = stroke.brush;
      frame.minDiameter = options.minDiameterPixels;
      frame.cull = options.cullOffscreen;
      frame.widthPixels = camera.widthPixels;
      frame.heightPixels = camera.heightPixels;
      projectStroke(stroke, projector, keyProjector ? &*keyProjector : nullptr, perspective, nearDepth, runs);
      StrokeStamper stamper(frame, out);
      for (const std::vector<Node>& run : runs) stamper.stamp(run);
    }
  });
}

SplatList generateScreenSplats(const std::vector<ScreenSplatStroke>& strokes, int widthPixels, int heightPixels,
                               const SplatGeneratorOptions& options) {
  std::vector<SplatList> blocks;
  SplatList result;
  generateInBlocks(strokes.size(), blocks, result, [&](std::size_t first, std::size_t last, SplatList& out) {
    std::vector<Node> nodes;
    for (std::size_t i = first; i < last; ++i) {
      const ScreenSplatStroke& stroke = strokes[i];
      StrokeFrame frame;
      frame.screenSpace = true;
      frame.fixedKey = stroke.depthKey;
      frame.strokeIndex = static_cast<std::uint32_t>(i);
      frame.opacity = stroke.opacity;
      frame.brush = stroke.brush;
      frame.minDiameter = options.minDiameterPixels;
      frame.cull = options.cullOffscreen;
      frame.widthPixels = widthPixels;
      frame.heightPixels = heightPixels;
      nodes.clear();
      for (std::size_t k = 0; k < stroke.sPixels.size(); ++k) {
        Node n;
        n.sPixels = stroke.sPixels[k];
        n.width = k < stroke.diameterPixels.size() ? stroke.diameterPixels[k] : 1.0;
        n.color = stroke.color;
        nodes.push_back(n);
      }
      StrokeStamper(frame, out).stamp(nodes);
    }
  });
  return result;
}

}  // namespace overcoat
