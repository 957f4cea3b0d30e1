#include "paint/sculpt_carry.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <tbb/parallel_for.h>

#include "geometry/segment_distance.h"
#include "util/error.h"

namespace overcoat {
namespace {

// A segment's bounds.
Aabb boundsOf(const Vec3& a, const Vec3& b) {
  Aabb box;
  box.extend(a);
  box.extend(b);
  return box;
}

// The distance from the segment [a, b] to the kernel's centerline.
double centerlineDistance(const Vec3& a, const Vec3& b, const SculptStroke& kernel) {
  const std::vector<Vec3>& c = kernel.pointsWorld;
  if (c.size() == 1) return segmentSegmentDistance(a, b, c[0], c[0]);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < c.size(); ++k) best = std::min(best, segmentSegmentDistance(a, b, c[k], c[k + 1]));
  return best;
}

// Whether the kernel changes the field anywhere the stroke's embedding looks: within half
// the stroke's width of a point, or of its view ray between the camera and the point (a
// bump raised in front of a stroke takes its hit; a hair slides along its rays).
bool reaches(const SculptStroke& kernel, const Aabb& support, const PaintingStroke& piece, const Camera* camera,
             double marginWorld) {
  for (std::size_t i = 0; i < piece.pointsWorld.size(); ++i) {
    const Vec3& p = piece.pointsWorld[i];
    const double halfWidth = (i < piece.widthWorld.size() ? 0.5 * piece.widthWorld[i] : 0.0) + marginWorld;
    Vec3 start = p;
    if (camera && i < piece.rays.size()) {
      // Back along the ray to the eye (perspective) or the eye's plane (orthographic).
      const double along = piece.rays[i].dot(camera->forward()), depth = camera->viewDepth(p);
      if (along > 0.0 && depth > 0.0) start = p - piece.rays[i] * (depth / along);
    }
    if (!support.expanded(halfWidth).intersects(boundsOf(start, p))) continue;
    if (centerlineDistance(start, p, kernel) < kernel.radius + halfWidth) return true;
  }
  return false;
}

}  // namespace

std::vector<std::size_t> strokesReachedBySculpt(const DocumentState& state, std::size_t sculptAction, double marginWorld) {
  if (sculptAction >= state.actions.size() || state.actions[sculptAction].input.type != ActionType::Sculpt)
    throw ArgumentError("sculpt", "action " + std::to_string(sculptAction) + " is not a sculpt");
  const DocumentAction& sculpt = state.actions[sculptAction];
  std::vector<SculptStroke> kernels;
  std::vector<Aabb> supports;
  for (const PaintingSculpt& s : sculpt.sculpts) {
    kernels.push_back(SculptStroke{s.pointsWorld, s.radius, s.amplitude});
    supports.push_back(kernels.back().supportBounds());
  }
  std::vector<std::size_t> reached;
  for (std::size_t a = 0; a < sculptAction; ++a) {
    const DocumentAction& action = state.actions[a];
    if (action.input.type != ActionType::Stroke || action.input.pinned || action.input.proxy != sculpt.input.proxy)
      continue;
    bool hit = false;
    const ScriptCamera* camera = state.findCamera(action.input.camera);
    for (std::size_t k = 0; k < kernels.size() && !hit; ++k)
      for (const PaintingStroke& piece : action.pieces)
        if (reaches(kernels[k], supports[k], piece, camera ? &camera->camera : nullptr, marginWorld)) {
          hit = true;
          break;
        }
    if (hit) reached.push_back(a);
  }
  return reached;
}

std::vector<CarriedStroke> carryStrokes(const DocumentCanvas& canvas, const DocumentState& state,
                                        const std::vector<std::size_t>& strokeActions, Interrupter* interrupter) {
  for (std::size_t a : strokeActions)
    if (a >= state.actions.size() || state.actions[a].input.type != ActionType::Stroke)
      throw ArgumentError("stroke action " + std::to_string(a), "not a stroke of the painting");
  // Each stroke is embedded on its own from the same canvas, so they run side by side and
  // give what one after another would (the cache answers alike whatever it has filled).
  std::vector<CarriedStroke> carried(strokeActions.size());
  std::vector<std::exception_ptr> failures(strokeActions.size());
  const InterruptScope interrupt(interrupter, "moving the strokes");
  std::mutex asking;  // the interrupter is asked from one thread at a time
  std::size_t done = 0;
  // Before each stroke (a stop asked meanwhile starts no more) and after it (its percent).
  const auto ask = [&](std::size_t finished) {
    std::lock_guard lock(asking);
    done += finished;
    interrupt.step(done, strokeActions.size());
  };
  tbb::parallel_for(std::size_t{0}, strokeActions.size(), [&](std::size_t k) {
    try {
      ask(0);
      const DocumentAction& before = state.actions[strokeActions[k]];
      ActionEmbedding again = embedAction(canvas, state, before.input);
      CarriedStroke& c = carried[k];
      c.action = strokeActions[k];
      c.moved = strokeDisplacement(before.pieces, again.action.pieces);
      c.embedded = std::move(again.action);
      c.reports = std::move(again.reports);
      ask(1);
    } catch (...) {
      failures[k] = std::current_exception();
    }
  });
  for (std::size_t k = 0; k < failures.size(); ++k) {
    if (!failures[k]) continue;
    try {
      std::rethrow_exception(failures[k]);
    } catch (const ArgumentError& e) {
      throw ArgumentError("stroke action " + std::to_string(strokeActions[k]), e.what());  // the first, in order
    }
  }
  return carried;
}

double carryMarginWorld(const DocumentCanvas& canvas, const std::string& proxy) {
  const FieldCache* cache = canvas.cache(proxy);
  return cache ? std::sqrt(3.0) * cache->voxelSize() : 0.0;
}

}  // namespace overcoat
