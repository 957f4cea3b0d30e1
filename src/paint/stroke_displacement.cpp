#include "paint/stroke_displacement.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overcoat {
namespace {

StrokeDisplacement summarize(std::vector<double> moves, bool resplit) {
  StrokeDisplacement d;
  d.resplit = resplit;
  if (moves.empty()) return d;
  for (double m : moves) {
    d.maxWorld = std::max(d.maxWorld, m);
    d.meanWorld += m;
  }
  d.meanWorld /= double(moves.size());
  const std::size_t mid = moves.size() / 2;
  std::nth_element(moves.begin(), moves.begin() + std::ptrdiff_t(mid), moves.end());
  d.medianWorld = moves[mid];
  if (moves.size() % 2 == 0)  // the lower middle is the largest below it
    d.medianWorld = 0.5 * (d.medianWorld + *std::max_element(moves.begin(), moves.begin() + std::ptrdiff_t(mid)));
  return d;
}

double nearestMove(const Vec3& p, const std::vector<PaintingStroke>& after) {
  double best = std::numeric_limits<double>::infinity();
  for (const PaintingStroke& s : after)
    for (const Vec3& q : s.pointsWorld) best = std::min(best, (p - q).norm());
  return std::isfinite(best) ? best : 0.0;
}

// Pieces correspond one to one when the stroke split alike.
bool piecesCorrespond(const std::vector<PaintingStroke>& before, const std::vector<PaintingStroke>& after) {
  return before.size() == after.size();
}

std::vector<double> correspondingMoves(const PaintingStroke& o, const PaintingStroke& n) {
  std::vector<double> moves;
  const std::size_t count = std::min(o.pointsWorld.size(), n.pointsWorld.size());
  for (std::size_t i = 0; i < count; ++i) moves.push_back((o.pointsWorld[i] - n.pointsWorld[i]).norm());
  return moves;
}

std::vector<double> nearestMoves(const std::vector<PaintingStroke>& before, const std::vector<PaintingStroke>& after) {
  std::vector<double> moves;
  for (const PaintingStroke& o : before)
    for (const Vec3& p : o.pointsWorld) moves.push_back(nearestMove(p, after));
  return moves;
}

}  // namespace

std::vector<StrokeDisplacement> pieceDisplacements(const std::vector<PaintingStroke>& before,
                                                   const std::vector<PaintingStroke>& after) {
  std::vector<StrokeDisplacement> out;
  if (before.empty()) return out;
  if (!piecesCorrespond(before, after)) {
    out.push_back(summarize(nearestMoves(before, after), true));
    return out;
  }
  for (std::size_t k = 0; k < before.size(); ++k)
    out.push_back(summarize(correspondingMoves(before[k], after[k]),
                            before[k].pointsWorld.size() != after[k].pointsWorld.size()));
  return out;
}

StrokeDisplacement strokeDisplacement(const std::vector<PaintingStroke>& before, const std::vector<PaintingStroke>& after) {
  if (!piecesCorrespond(before, after)) return summarize(nearestMoves(before, after), !before.empty());
  std::vector<double> moves;
  bool resplit = false;
  for (std::size_t k = 0; k < before.size(); ++k) {
    const std::vector<double> m = correspondingMoves(before[k], after[k]);
    moves.insert(moves.end(), m.begin(), m.end());
    resplit |= before[k].pointsWorld.size() != after[k].pointsWorld.size();
  }
  return summarize(std::move(moves), resplit);
}

}  // namespace overcoat
