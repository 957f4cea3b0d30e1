#include "quality_cases.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "bench_meshes.h"
#include "embed/stroke_embedder.h"
#include "field/proxy_field.h"
#include "mesh/mesh_validation.h"
#include "naive_surface_placement.h"

namespace overcoat::bench {
namespace {

struct PolylineMeasures {
  double maxTurnDeg = 0.0;         // largest angle between consecutive segments, degrees
  double maxDepthJumpWorld = 0.0;  // largest |view depth difference| of consecutive points
  double maxDepthJumpOnLevelWorld = 0.0;  // the same, between consecutive points both on their level
};

// onLevel[i]: point i lies within the tolerance of the target level.
void measurePolyline(const std::vector<Vec3>& points, const std::vector<bool>& onLevel, const Camera& camera,
                     PolylineMeasures& m) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double jump = std::abs(camera.viewDepth(points[i]) - camera.viewDepth(points[i - 1]));
    m.maxDepthJumpWorld = std::max(m.maxDepthJumpWorld, jump);
    if (onLevel[i] && onLevel[i - 1]) m.maxDepthJumpOnLevelWorld = std::max(m.maxDepthJumpOnLevelWorld, jump);
  }
  std::vector<Vec3> segments;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Vec3 d = points[i] - points[i - 1];
    if (d.norm() > 1e-12) segments.push_back(d.normalized());
  }
  for (std::size_t i = 1; i < segments.size(); ++i)
    m.maxTurnDeg =
        std::max(m.maxTurnDeg, std::acos(std::clamp(segments[i - 1].dot(segments[i]), -1.0, 1.0)) * 180.0 / M_PI);
}

// A straight 100-point stroke between two image points given as fractions of the box the
// torus covers on the image (u right, v down); fractions outside [0, 1] leave the torus.
ScreenStroke line(const Vec2& lo, const Vec2& hi, double u0, double v0, double u1, double v1) {
  ScreenStroke s;
  s.widthPixels = 4.0;
  const Vec2 a = lo + Vec2(u0, v0).cwiseProduct(hi - lo), b = lo + Vec2(u1, v1).cwiseProduct(hi - lo);
  for (int i = 0; i < 100; ++i) {
    s.sPixels.push_back(a + (b - a) * (i / 99.0));
    s.pressure.push_back(1.0);
  }
  return s;
}

}  // namespace

BenchResults qualitySilhouetteCase(const BenchOptions& /*options: the case is not timed, so --quick changes nothing*/) {
  TriangleMesh mesh = bumpyTorus(320, 160);
  prepareProxyMesh(mesh);
  const ProxyField field(mesh);
  const double offsetWorld = 0.02;  // both methods aim at this height over the proxy

  // An oblique view: the hole and both tube silhouettes are visible.
  Camera camera;
  camera.eye = Vec3(0.0, -3.2, 2.0);
  camera.target = Vec3::Zero();
  camera.up = Vec3::UnitZ();
  camera.fovYDeg = 40.0;
  camera.widthPixels = 640;
  camera.heightPixels = 480;
  Vec2 lo = Vec2::Constant(1e30), hi = Vec2::Constant(-1e30);
  for (const Vec3& v : mesh.vertices) {
    const Vec2 s = camera.project(v);
    lo = lo.cwiseMin(s);
    hi = hi.cwiseMax(s);
  }
  // Strokes that start on the tube and cross an outer, inner (hole) or both silhouettes.
  const std::vector<ScreenStroke> strokes = {
      line(lo, hi, 0.50, 0.92, 0.50, -0.15), line(lo, hi, 0.30, 0.90, 0.30, -0.15),
      line(lo, hi, 0.80, 0.50, 1.15, 0.50),  line(lo, hi, 0.20, 0.50, -0.15, 0.50),
      line(lo, hi, 0.55, 0.95, 1.10, 0.25),  line(lo, hi, 0.40, 0.80, -0.10, 0.15),
      line(lo, hi, 0.10, 0.60, 0.90, 0.60),  line(lo, hi, 0.65, 0.05, 0.65, 0.45),
  };

  StrokeEmbedderOptions eo;
  eo.lengthScaleWorld = 0.5 * field.meshDistance().bounds().extent().maxCoeff();
  const StrokeEmbedder embedder(field, eo);
  ToolSettings tool;
  tool.level = offsetWorld;

  // On its level: |f - offset| within a quarter of the offset, on the exact field (both methods alike).
  const auto isOnLevel = [&](const Vec3& p) { return std::abs(field.sample(p).value - offsetWorld) <= 0.25 * offsetWorld; };
  // Embedded: an input point that was placed (not dropped) and lies on its level. The same
  // rule for both: ours places every point (a fallback too), the naive method drops the
  // points whose ray misses; a placed point off its level (our fallbacks, the naive offset
  // on a steep facet) does not count.
  std::size_t inputPoints = 0, oursEmbedded = 0, naiveEmbedded = 0, oursPlaced = 0, naivePlaced = 0,
              oursFallbacks = 0, pieces = 0;
  double oursMaxLevelError = 0.0;
  PolylineMeasures ours, naive;
  nlohmann::json perStroke = nlohmann::json::array();
  for (const ScreenStroke& stroke : strokes) {
    inputPoints += stroke.sPixels.size();
    const StrokeEmbedding e = embedder.embed(camera, stroke, tool);
    std::set<long> placedInputs, embedded;
    PolylineMeasures oursStroke;
    nlohmann::json jumpAt;
    for (const EmbeddedStroke& piece : e.pieces) {
      ++pieces;
      oursFallbacks += piece.fallbacks.size();
      for (std::size_t i = 0; i < piece.size(); ++i)
        if (piece.inputIndex[i] >= 0 && piece.pointsWorld[i].allFinite()) {
          placedInputs.insert(piece.inputIndex[i]);
          if (isOnLevel(piece.pointsWorld[i])) embedded.insert(piece.inputIndex[i]);
          oursMaxLevelError =
              std::max(oursMaxLevelError, std::abs(field.sample(piece.pointsWorld[i]).value - offsetWorld));
        }
      std::vector<bool> onLevel;
      for (const Vec3& p : piece.pointsWorld) onLevel.push_back(isOnLevel(p));
      measurePolyline(piece.pointsWorld, onLevel, camera, oursStroke);
      std::set<std::size_t> fallbackPoints;
      for (const DepthFallback& f : piece.fallbacks) fallbackPoints.insert(f.point);
      for (std::size_t i = 1; i < piece.size(); ++i) {
        const double jump =
            std::abs(camera.viewDepth(piece.pointsWorld[i]) - camera.viewDepth(piece.pointsWorld[i - 1]));
        if (jump >= oursStroke.maxDepthJumpWorld)
          jumpAt = {{"piece", piece.piece}, {"point", i}, {"points", piece.size()},
                    {"fallback_before", fallbackPoints.count(i - 1) > 0}, {"fallback_after", fallbackPoints.count(i) > 0},
                    {"s_before", {piece.sPixels[i - 1].x(), piece.sPixels[i - 1].y()}},
                    {"s_after", {piece.sPixels[i].x(), piece.sPixels[i].y()}},
                    {"f_before", field.sample(piece.pointsWorld[i - 1]).value},
                    {"f_after", field.sample(piece.pointsWorld[i]).value}};
      }
    }
    oursEmbedded += embedded.size();
    oursPlaced += placedInputs.size();

    // The naive method: missed points dropped, the rest joined in stroke order.
    std::vector<Vec3> placed;
    for (const std::optional<Vec3>& p : placeOnSurface(mesh, camera, stroke.sPixels, offsetWorld))
      if (p) placed.push_back(*p);
    naivePlaced += placed.size();
    PolylineMeasures naiveStroke;
    std::vector<bool> naiveOnLevel;
    for (const Vec3& p : placed) naiveOnLevel.push_back(isOnLevel(p));
    const std::size_t naiveOnLevelCount = static_cast<std::size_t>(std::count(naiveOnLevel.begin(), naiveOnLevel.end(), true));
    naiveEmbedded += naiveOnLevelCount;
    measurePolyline(placed, naiveOnLevel, camera, naiveStroke);

    ours.maxTurnDeg = std::max(ours.maxTurnDeg, oursStroke.maxTurnDeg);
    ours.maxDepthJumpWorld = std::max(ours.maxDepthJumpWorld, oursStroke.maxDepthJumpWorld);
    ours.maxDepthJumpOnLevelWorld = std::max(ours.maxDepthJumpOnLevelWorld, oursStroke.maxDepthJumpOnLevelWorld);
    naive.maxDepthJumpOnLevelWorld = std::max(naive.maxDepthJumpOnLevelWorld, naiveStroke.maxDepthJumpOnLevelWorld);
    naive.maxTurnDeg = std::max(naive.maxTurnDeg, naiveStroke.maxTurnDeg);
    naive.maxDepthJumpWorld = std::max(naive.maxDepthJumpWorld, naiveStroke.maxDepthJumpWorld);
    perStroke.push_back({{"ours_embedded", embedded.size()},
                         {"naive_embedded", naiveOnLevelCount},
                         {"ours_placed", placedInputs.size()},
                         {"naive_placed", placed.size()},
                         {"ours_pieces", e.pieces.size()},
                         {"ours_turn_deg", oursStroke.maxTurnDeg},
                         {"naive_turn_deg", naiveStroke.maxTurnDeg},
                         {"ours_depth_jump", oursStroke.maxDepthJumpWorld},
                         {"ours_depth_jump_at", jumpAt},
                         {"naive_depth_jump", naiveStroke.maxDepthJumpWorld}});
  }

  const double diag = field.meshDistance().bounds().diagonal();
  const std::string peer = "naive: ray hit + fixed normal offset (Grease Pencil surface placement)";
  BenchResults out;
  BenchResult turn = plainResult("quality.silhouette", ours.maxTurnDeg, "deg");
  turn.peer = peer;
  turn.peerValue = naive.maxTurnDeg;
  turn.extra = {{"strokes", strokes.size()},
                {"input_points", inputPoints},
                {"mesh_triangles", mesh.triangles.size()},
                {"offset_world", offsetWorld},
                {"ours_pieces", pieces},
                {"ours_fallbacks", oursFallbacks},
                {"ours_max_level_error", oursMaxLevelError},
                {"per_stroke", perStroke}};
  out.push_back(turn);
  BenchResult fraction =
      plainResult("quality.silhouette.embedded_fraction", double(oursEmbedded) / double(inputPoints), "fraction");
  fraction.peer = peer;
  fraction.peerValue = double(naiveEmbedded) / double(inputPoints);
  fraction.extra = {{"embedded", "input points placed and on their level: |f - offset| <= 0.25 offset on the exact "
                                 "field; a dropped point or a fallback off its level does not count"},
                    {"input_points", inputPoints},
                    {"ours_on_level", oursEmbedded},
                    {"ours_placed", oursPlaced},
                    {"ours_fallbacks", oursFallbacks},
                    {"naive_on_level", naiveEmbedded},
                    {"naive_placed", naivePlaced}};
  out.push_back(fraction);
  BenchResult jump = plainResult("quality.silhouette.depth_jump", ours.maxDepthJumpWorld, "world");
  jump.peer = peer;
  jump.peerValue = naive.maxDepthJumpWorld;
  jump.extra = {{"bbox_diagonal_world", diag}, {"within", "ours: each piece; naive: the placed points in order"}};
  out.push_back(jump);
  BenchResult onLevelJump =
      plainResult("quality.silhouette.depth_jump_on_level", ours.maxDepthJumpOnLevelWorld, "world");
  onLevelJump.peer = peer;
  onLevelJump.peerValue = naive.maxDepthJumpOnLevelWorld;
  onLevelJump.extra = {{"on_level", "|f - offset| <= 0.25 offset on the exact field, both neighbours"}};
  out.push_back(onLevelJump);
  return out;
}

}  // namespace overcoat::bench
