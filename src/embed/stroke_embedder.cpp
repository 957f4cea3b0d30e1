#include "embed/stroke_embedder.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "util/error.h"

namespace overcoat {
namespace {

// Nearest depth a point may take: in front of a perspective eye; on or beyond an
// orthographic camera's eye plane.
double nearDepth(const Camera& camera, double lengthScale) {
  return camera.projection == Projection::Perspective ? 1e-4 * lengthScale : 0.0;
}

void validateStroke(const ScreenStroke& stroke, std::size_t maxPoints) {
  const std::string where = "stroke";
  if (stroke.sPixels.empty()) throw ArgumentError(where, "the stroke has no points");
  if (stroke.sPixels.size() > maxPoints) {
    std::ostringstream os;
    os << "the stroke has " << stroke.sPixels.size() << " points; at most " << maxPoints << " are accepted";
    throw ArgumentError(where, os.str());
  }
  if (stroke.pressure.size() != stroke.sPixels.size())
    throw ArgumentError(where, "pressure must have one value per point");
  if (!std::isfinite(stroke.widthPixels) || stroke.widthPixels < 0.0)
    throw ArgumentError(where, "the width must be a finite number of pixels >= 0");
  for (std::size_t i = 0; i < stroke.sPixels.size(); ++i) {
    if (!stroke.sPixels[i].allFinite() || !std::isfinite(stroke.pressure[i]) || stroke.pressure[i] < 0.0) {
      std::ostringstream os;
      os << "point " << i << " is not finite or has a negative pressure";
      throw ArgumentError(where, os.str());
    }
  }
}

// Any unit vector orthogonal to n (unit).
Vec3 anyPerpendicular(const Vec3& n) {
  const Vec3 axis = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return n.cross(axis).normalized();
}

}  // namespace

StrokeEmbedder::StrokeEmbedder(const CanvasField& field, StrokeEmbedderOptions options)
    : field_(field), options_(std::move(options)) {
  if (options_.lengthScaleWorld > 0.0) {
    lengthScale_ = options_.lengthScaleWorld;
  } else {
    const Aabb box = field_.bounds();
    const double half = box.empty() ? 0.0 : 0.5 * box.extent().maxCoeff();
    lengthScale_ = half > 0.0 && std::isfinite(half) ? half : 1.0;
  }
}

StrokeEmbedding StrokeEmbedder::embed(const Camera& camera, const ScreenStroke& stroke, const ToolSettings& tool) const {
  camera.validate("camera");
  validateStroke(stroke, options_.maxInputPoints);
  if (!std::isfinite(tool.level) || !std::isfinite(tool.endLevel) || !std::isfinite(tool.jitter.amount) ||
      tool.jitter.amount < 0.0)
    throw ArgumentError("tool", "levels and the jitter amount must be finite (jitter >= 0)");
  const std::vector<double> offsets = levelOffsets(tool.jitter, stroke.sPixels.size());
  return tool.crossesLevels() ? embedAcrossLevels(camera, stroke, tool, offsets)
                              : embedOnLevel(camera, stroke, tool, offsets);
}

void StrokeEmbedder::setDepthBounds(const Camera& camera, StrokeProblem& problem) const {
  problem.tMinRay = nearDepth(camera, lengthScale_);
  // Far bound: where the furthest ray leaves the region that can hold any of the levels,
  // plus the region's size, so the optimiser has room but cannot run off to infinity.
  const Aabb box = field_.bounds();
  const double diag = std::max(box.diagonal(), lengthScale_);
  double far = problem.tMinRay;
  for (std::size_t i = 0; i < problem.size(); ++i) {
    double tEnter, tExit;
    if (levelDepthRange(field_, problem.rays[i], problem.targetLevels[i], problem.tMinRay, tEnter, tExit))
      far = std::max(far, tExit);
    else
      far = std::max(far, (box.center() - problem.rays[i].origin).dot(problem.rays[i].direction));
  }
  problem.tMaxRay = far + diag;
}

void StrokeEmbedder::optimize(const Camera& camera, EmbeddedStroke& piece) const {
  for (double& t : piece.tRay) t = std::clamp(t, piece.problem.tMinRay, piece.problem.tMaxRay);
  piece.optimization = optimizeDepthsCoarseToFine(field_, piece.problem, piece.tRay, options_.optimizer);
  piece.updatePoints(camera);
}

StrokeEmbedding StrokeEmbedder::embedOnLevel(const Camera& camera, const ScreenStroke& stroke, const ToolSettings& tool,
                                             const std::vector<double>& offsets) const {
  const double tMin = nearDepth(camera, lengthScale_);
  const NodeInitialiser initialise = [&](RefinementNode& node) {
    node.ray = camera.rayThrough(node.sPixels);
    node.depth = initialDepth(field_, node.ray, tool.level + node.levelOffset, tMin, options_.init);
  };

  std::vector<RefinementNode> nodes(stroke.sPixels.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    nodes[i].sPixels = stroke.sPixels[i];
    nodes[i].pressure = stroke.pressure[i];
    nodes[i].levelOffset = offsets[i];
    nodes[i].inputIndex = static_cast<long>(i);
  }
  tbb::parallel_for(std::size_t(0), nodes.size(), [&](std::size_t i) { initialise(nodes[i]); });

  RefinedStroke refined;
  if (options_.refineLevelStrokes) {
    refined = refineStroke(std::move(nodes), camera, initialise, options_.refinement);
  } else {
    refined.nodes = std::move(nodes);
    refined.cutAfter.assign(refined.nodes.size() - 1, false);
  }

  StrokeEmbedding out;
  out.anyHit = std::any_of(refined.nodes.begin(), refined.nodes.end(),
                           [](const RefinementNode& n) { return n.depth.hit(); });
  std::size_t begin = 0;
  const std::size_t count = refined.nodes.size();
  for (std::size_t end = 1; end <= count; ++end) {
    if (end < count && !refined.cutAfter[end - 1]) continue;
    EmbeddedStroke piece;
    piece.widthPixels = stroke.widthPixels;
    piece.problem.weights = toolWeights(EmbedTool::LevelSet);
    piece.problem.lengthScaleWorld = lengthScale_;
    for (std::size_t i = begin; i < end; ++i) {
      const RefinementNode& node = refined.nodes[i];
      piece.sPixels.push_back(node.sPixels);
      piece.pressure.push_back(node.pressure);
      piece.inputIndex.push_back(node.inputIndex);
      piece.tRay.push_back(node.depth.tRay);
      piece.problem.rays.push_back(node.ray);
      piece.problem.targetLevels.push_back(tool.level + node.levelOffset);
      piece.problem.levelWeights.push_back(1.0);
      if (!node.depth.hit()) piece.fallbacks.push_back({i - begin, node.depth.source, node.depth.residual});
      if (node.inputIndex < 0) ++piece.insertedPoints;
    }
    setDepthBounds(camera, piece.problem);
    out.pieces.push_back(std::move(piece));
    begin = end;
  }
  out.splits = out.pieces.size() - 1;
  for (std::size_t k = 0; k < out.pieces.size(); ++k) {
    out.pieces[k].piece = k;
    out.pieces[k].pieceCount = out.pieces.size();
  }
  // Pieces are independent problems.
  tbb::parallel_for(std::size_t(0), out.pieces.size(), [&](std::size_t k) { optimize(camera, out.pieces[k]); });
  return out;
}

StrokeEmbedding StrokeEmbedder::embedAcrossLevels(const Camera& camera, const ScreenStroke& stroke,
                                                  const ToolSettings& tool, const std::vector<double>& offsets) const {
  const std::size_t n = stroke.sPixels.size();
  const double tMin = nearDepth(camera, lengthScale_);
  const double startLevel = tool.level + offsets.front();
  const double endLevel = tool.endLevel + offsets.back();

  EmbeddedStroke piece;
  piece.widthPixels = stroke.widthPixels;
  piece.sPixels = stroke.sPixels;
  piece.pressure = stroke.pressure;
  piece.problem.weights = toolWeights(tool.tool);
  piece.problem.lengthScaleWorld = lengthScale_;
  for (std::size_t i = 0; i < n; ++i) {
    piece.inputIndex.push_back(static_cast<long>(i));
    piece.problem.rays.push_back(camera.rayThrough(stroke.sPixels[i]));
  }

  // Ends traced to their levels (3.3.5); inner depths linear in 2D arc length between them.
  const InitialDepth first = initialDepth(field_, piece.problem.rays.front(), startLevel, tMin, options_.init);
  const InitialDepth last =
      n > 1 ? initialDepth(field_, piece.problem.rays.back(), endLevel, tMin, options_.init) : first;
  if (!first.hit()) piece.fallbacks.push_back({0, first.source, first.residual});
  if (n > 1 && !last.hit()) piece.fallbacks.push_back({n - 1, last.source, last.residual});

  std::vector<double> arc(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + (stroke.sPixels[i] - stroke.sPixels[i - 1]).norm();
  piece.tRay.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = n == 1 ? 0.0 : (arc.back() > 0.0 ? arc[i] / arc.back() : static_cast<double>(i) / (n - 1));
    piece.tRay[i] = (1.0 - u) * first.tRay + u * last.tRay;
    // Only the ends have a level weight; inner targets are informative only.
    piece.problem.targetLevels.push_back((1.0 - u) * startLevel + u * endLevel);
    piece.problem.levelWeights.push_back(i == 0 || i + 1 == n ? 1.0 : 0.0);
  }
  piece.problem.targetLevels.back() = endLevel;
  piece.problem.targetLevels.front() = startLevel;  // a one-point stroke sits on the start level

  // The artificial fixed point before p_1 (3.3.3), from the initial p_1.
  if (n > 1) {
    const Vec3 p1 = piece.problem.rays.front().at(first.tRay);
    const Vec3 pn = piece.problem.rays.back().at(last.tRay);
    const FieldSample s = field_.sample(p1);
    const double gNorm = s.gradient.norm();
    const Vec3 normal = gNorm > 0.0 ? Vec3(s.gradient / gNorm) : Vec3(-piece.problem.rays.front().direction);
    double polyline = 0.0;
    for (std::size_t i = 1; i < n; ++i)
      polyline += (piece.problem.rays[i].at(piece.tRay[i]) - piece.problem.rays[i - 1].at(piece.tRay[i - 1])).norm();
    // Far away compared with how far p_1 moves along its ray while optimising, so the
    // direction q_0 -> p_1 stays the one chosen here (the angle term sees directions only).
    double spacing = options_.fixedPointSpacing * polyline;
    if (!(spacing > 1e-6 * lengthScale_)) spacing = lengthScale_;
    Vec3 leave;  // the direction the stroke should leave p_1 in
    if (tool.tool == EmbedTool::Hair) {
      // Along the gradient, outward when the end level is above the start level, else inward.
      leave = endLevel >= startLevel ? normal : Vec3(-normal);
    } else {
      // Tangential, towards p_n: the tangent with the largest angle to p_n - p_1 points away.
      const Vec3 chord = pn - p1;
      const Vec3 tangential = chord - chord.dot(normal) * normal;
      leave = tangential.norm() > 1e-9 * lengthScale_ ? Vec3(tangential.normalized()) : anyPerpendicular(normal);
    }
    piece.problem.fixedPointWorld = p1 - spacing * leave;
  }

  setDepthBounds(camera, piece.problem);
  StrokeEmbedding out;
  out.anyHit = first.hit() || last.hit();
  optimize(camera, piece);
  out.pieces.push_back(std::move(piece));
  return out;
}

DepthOptimizerResult StrokeEmbedder::polish(EmbeddedStroke& stroke, const Camera& camera, const CanvasField& field,
                                            int maxIterations) const {
  DepthOptimizerOptions options = options_.optimizer;
  options.maxIterations = std::max(maxIterations, 1);
  DepthOptimizerResult result = optimizeDepths(field, stroke.problem, stroke.tRay, options);
  stroke.updatePoints(camera);
  return result;
}

}  // namespace overcoat
