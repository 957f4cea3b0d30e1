#include "paint/sculpt_carry.h"

#include <algorithm>

#include "field/sculpt_index.h"
#include "util/error.h"

namespace overcoat {
namespace {

bool reaches(const SculptStroke& kernel, const Aabb& support, const PaintingStroke& piece) {
  for (std::size_t i = 0; i < piece.pointsWorld.size(); ++i) {
    const Vec3& p = piece.pointsWorld[i];
    const double halfWidth = i < piece.widthWorld.size() ? 0.5 * piece.widthWorld[i] : 0.0;
    if (!support.expanded(halfWidth).contains(p)) continue;
    if (polylineDistance(p, kernel) < kernel.radius + halfWidth) return true;
  }
  return false;
}

}  // namespace

std::vector<std::size_t> strokesReachedBySculpt(const DocumentState& state, std::size_t sculptAction) {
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
    for (std::size_t k = 0; k < kernels.size() && !hit; ++k)
      for (const PaintingStroke& piece : action.pieces)
        if (reaches(kernels[k], supports[k], piece)) {
          hit = true;
          break;
        }
    if (hit) reached.push_back(a);
  }
  return reached;
}

std::vector<CarriedStroke> carryStrokes(const DocumentCanvas& canvas, const DocumentState& state,
                                        const std::vector<std::size_t>& strokeActions) {
  std::vector<CarriedStroke> carried;
  for (std::size_t a : strokeActions) {
    if (a >= state.actions.size()) throw ArgumentError("sculpt", "no stroke action " + std::to_string(a));
    const DocumentAction& before = state.actions[a];
    ActionEmbedding again = embedAction(canvas, state, before.input);
    CarriedStroke c;
    c.action = a;
    c.moved = strokeDisplacement(before.pieces, again.action.pieces);
    c.embedded = std::move(again.action);
    c.reports = std::move(again.reports);
    carried.push_back(std::move(c));
  }
  return carried;
}

}  // namespace overcoat
