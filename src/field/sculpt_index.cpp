#include "field/sculpt_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "field/sculpt_kernel.h"
#include "geometry/triangle_closest_point.h"
#include "util/error.h"

namespace overcoat {
namespace {

constexpr int kCoordBits = 21;
constexpr int kCoordOffset = 1 << (kCoordBits - 1);

// Squared distance from p to the polyline segment `segment` of `s`, and the closest point:
// evaluate() compares it with R^2 first, so segments out of reach cost no square root.
double segmentDistanceSquared(const Vec3& p, const SculptStroke& s, std::uint32_t segment, Vec3& closest) {
  const Vec3& a = s.pointsWorld[segment];
  const Vec3& b = s.pointsWorld.size() > 1 ? s.pointsWorld[segment + 1] : a;
  closest = a + closestParameterOnSegment(p, a, b) * (b - a);
  return (p - closest).squaredNorm();
}

// Distance from p to the polyline segment `segment` of `s`, and the closest point.
double segmentDistance(const Vec3& p, const SculptStroke& s, std::uint32_t segment, Vec3& closest) {
  return std::sqrt(segmentDistanceSquared(p, s, segment, closest));
}

// Adds stroke `id`'s contribution, given its closest centerline point q at distance r.
void accumulate(SculptEvaluation& e, const Vec3& p, std::uint32_t id, const SculptStroke& s, double r, const Vec3& q,
                const SculptIndex::ContributionSink* perStroke) {
  if (r >= s.radius) return;
  const double value = s.amplitude * sculptKernel(r, s.radius);
  const Vec3 gradient = r > 0.0 ? Vec3(s.amplitude * sculptKernelDerivative(r, s.radius) * (p - q) / r) : Vec3::Zero();
  e.value += value;
  e.gradient += gradient;
  e.lipschitz += std::abs(s.amplitude) * sculptKernelLipschitz(s.radius);
  ++e.contributing;
  if (perStroke) (*perStroke)(id, value, gradient);
}

}  // namespace

SculptContribution sculptStrokeContribution(const Vec3& p, const SculptStroke& s) {
  SculptContribution c;
  double best2 = s.radius * s.radius;
  Vec3 bestQ = Vec3::Zero();
  const std::size_t segments = std::max<std::size_t>(1, s.pointsWorld.size() - 1);
  for (std::uint32_t k = 0; k < segments; ++k) {
    // The segment's box grown by R rejects most segments without a closest-point search.
    const Vec3& a = s.pointsWorld[k];
    const Vec3& b = s.pointsWorld.size() > 1 ? s.pointsWorld[k + 1] : a;
    const Vec3 outside = (p - a.cwiseMax(b)).cwiseMax(a.cwiseMin(b) - p).cwiseMax(0.0);
    if (outside.squaredNorm() >= best2) continue;
    Vec3 q;
    const double r2 = segmentDistanceSquared(p, s, k, q);
    if (r2 < best2) {
      best2 = r2;
      bestQ = q;
      c.inside = true;
    }
  }
  if (!c.inside) return c;
  const double r = std::sqrt(best2);
  c.value = s.amplitude * sculptKernel(r, s.radius);
  if (r > 0.0) c.gradient = s.amplitude * sculptKernelDerivative(r, s.radius) * (p - bestQ) / r;
  return c;
}

double polylineDistance(const Vec3& p, const SculptStroke& s) {
  double best2 = std::numeric_limits<double>::infinity();
  const std::size_t segments = std::max<std::size_t>(1, s.pointsWorld.size() - 1);
  for (std::uint32_t k = 0; k < segments; ++k) {
    Vec3 q;
    best2 = std::min(best2, segmentDistanceSquared(p, s, k, q));
  }
  return std::sqrt(best2);
}

SculptIndex::SculptIndex(double cellSize) : cellSize_(cellSize) {
  if (!(cellSize > 0.0) || !std::isfinite(cellSize))
    throw ArgumentError("SculptIndex", "cell size must be positive and finite");
}

void SculptIndex::clear() {
  cells_.clear();
  large_.clear();
}

Eigen::Vector3i SculptIndex::cellOf(const Vec3& p) const {
  Eigen::Vector3i c;
  for (int k = 0; k < 3; ++k) {
    const double v = std::floor(p[k] / cellSize_);
    // A NaN point gets cell 0 (its answer is NaN anyway) rather than an undefined cast.
    c[k] = std::isnan(v) ? 0 : static_cast<int>(std::clamp(v, -double(kCoordOffset - 1), double(kCoordOffset - 1)));
  }
  return c;
}

std::uint64_t SculptIndex::key(int x, int y, int z) const {
  const auto u = [](int v) { return static_cast<std::uint64_t>(v + kCoordOffset); };
  return (u(x) << (2 * kCoordBits)) | (u(y) << kCoordBits) | u(z);
}

void SculptIndex::add(std::uint32_t id, const SculptStroke& stroke) {
  if (!(stroke.radius > 0.0) || !std::isfinite(stroke.radius))
    throw ArgumentError("sculpt stroke " + std::to_string(id), "radius must be positive and finite");
  if (stroke.pointsWorld.empty())
    throw ArgumentError("sculpt stroke " + std::to_string(id), "has no points");
  for (const Vec3& p : stroke.pointsWorld)
    if (!p.allFinite()) throw ArgumentError("sculpt stroke " + std::to_string(id), "has a non-finite point");
  if (!std::isfinite(stroke.amplitude))
    throw ArgumentError("sculpt stroke " + std::to_string(id), "amplitude must be finite");

  const Aabb support = stroke.supportBounds();
  if ((support.extent() / cellSize_).maxCoeff() > kMaxCellsPerAxis) {
    large_.push_back(id);
    return;
  }
  const std::size_t segments = std::max<std::size_t>(1, stroke.pointsWorld.size() - 1);
  for (std::uint32_t k = 0; k < segments; ++k) {
    const Vec3& a = stroke.pointsWorld[k];
    const Vec3& b = stroke.pointsWorld.size() > 1 ? stroke.pointsWorld[k + 1] : a;
    Aabb box;
    box.extend(a);
    box.extend(b);
    box = box.expanded(stroke.radius);
    Entry entry{id, k, {}, 0.0f};
    const Vec3 mid = 0.5 * (a + b);
    double rounding = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      entry.centre[axis] = static_cast<float>(mid[axis]);
      rounding += std::abs(double(entry.centre[axis]) - mid[axis]);
    }
    const double reach = (stroke.radius + 0.5 * (b - a).norm() + rounding) * (1.0 + 1e-6);
    entry.reach2 = std::nextafter(static_cast<float>(reach * reach), std::numeric_limits<float>::infinity());
    const Eigen::Vector3i lo = cellOf(box.lo), hi = cellOf(box.hi);
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) {
          // Skip cells the capsule cannot reach: distance from the segment to the cell centre
          // exceeds R plus the cell's half diagonal.
          const Vec3 centre = (Vec3(x, y, z) + Vec3::Constant(0.5)) * cellSize_;
          const Vec3 q = a + closestParameterOnSegment(centre, a, b) * (b - a);
          if ((centre - q).norm() > stroke.radius + 0.8660254037844387 * cellSize_) continue;
          cells_[key(x, y, z)].push_back(entry);
        }
  }
}

SculptEvaluation SculptIndex::evaluate(const Vec3& p, const std::vector<SculptStroke>& strokes,
                                       const ContributionSink* perStroke) const {
  SculptEvaluation e;
  for (const std::uint32_t id : large_) {
    const SculptStroke& s = strokes[id];
    const std::size_t segments = std::max<std::size_t>(1, s.pointsWorld.size() - 1);
    double best = std::numeric_limits<double>::infinity();
    Vec3 bestQ = Vec3::Zero();
    for (std::uint32_t k = 0; k < segments; ++k) {
      Vec3 q;
      const double r = segmentDistance(p, s, k, q);
      if (r < best) best = r, bestQ = q;
    }
    accumulate(e, p, id, s, best, bestQ, perStroke);
  }
  const Eigen::Vector3i c = cellOf(p);
  const auto it = cells_.find(key(c.x(), c.y(), c.z()));
  if (it == cells_.end()) return e;
  const std::vector<Entry>& entries = it->second;
  // Entries of one stroke are contiguous (strokes are added whole, in id order).
  for (std::size_t i = 0; i < entries.size();) {
    const std::uint32_t id = entries[i].stroke;
    const SculptStroke* s = nullptr;  // read only once a segment may reach p
    double best2 = 0.0;               // then R^2: only segments within the support matter
    Vec3 bestQ = Vec3::Zero();
    bool inside = false;
    for (; i < entries.size() && entries[i].stroke == id; ++i) {
      if (!entries[i].mayReach(p)) continue;
      if (!s) {
        s = &strokes[id];
        best2 = s->radius * s->radius;
      }
      Vec3 q;
      const double r2 = segmentDistanceSquared(p, *s, entries[i].segment, q);
      if (r2 < best2) {
        best2 = r2;
        bestQ = q;
        inside = true;
      }
    }
    if (inside) accumulate(e, p, id, *s, std::sqrt(best2), bestQ, perStroke);
  }
  return e;
}

void SculptIndex::forEachCandidate(const Vec3& p, const std::function<void(std::uint32_t)>& visit) const {
  for (const std::uint32_t id : large_) visit(id);
  const Eigen::Vector3i c = cellOf(p);
  const auto it = cells_.find(key(c.x(), c.y(), c.z()));
  if (it == cells_.end()) return;
  // Entries of one stroke are contiguous (strokes are added whole, in id order).
  std::uint32_t last = ~0u;
  for (const Entry& e : it->second)
    if (e.stroke != last) visit(last = e.stroke);
}

void SculptIndex::forEachCandidateIn(const Aabb& box, const std::function<void(std::uint32_t)>& visit) const {
  for (const std::uint32_t id : large_) visit(id);
  const Eigen::Vector3i lo = cellOf(box.lo), hi = cellOf(box.hi);
  std::vector<std::uint32_t> seen;
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const auto it = cells_.find(key(x, y, z));
        if (it == cells_.end()) continue;
        std::uint32_t last = ~0u;
        for (const Entry& e : it->second)
          if (e.stroke != last) seen.push_back(last = e.stroke);
      }
  std::sort(seen.begin(), seen.end());
  seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
  for (const std::uint32_t id : seen) visit(id);
}

SculptEvaluation SculptIndex::evaluateBruteForce(const Vec3& p, const std::vector<SculptStroke>& strokes) {
  SculptEvaluation e;
  for (std::uint32_t id = 0; id < strokes.size(); ++id) {
    const SculptStroke& s = strokes[id];
    double best = std::numeric_limits<double>::infinity();
    Vec3 bestQ = Vec3::Zero();
    const std::size_t segments = std::max<std::size_t>(1, s.pointsWorld.size() - 1);
    for (std::uint32_t k = 0; k < segments; ++k) {
      Vec3 q;
      const double r = segmentDistance(p, s, k, q);
      if (r < best) {
        best = r;
        bestQ = q;
      }
    }
    accumulate(e, p, id, s, best, bestQ, nullptr);
  }
  return e;
}

namespace {

// Gathers the step bound from (stroke, segment distance) pairs in one pass, in any order.
// A stroke with any segment within R + margin holds p: its Lipschitz term is counted once.
// Every other segment bounds the support distance; a holding stroke's far segments may
// lower it too, which keeps it a lower bound (and they are at least `margin` away).
class StepBoundAccumulator {
 public:
  StepBoundAccumulator(double margin, double supportDistance) : margin_(margin) { bound_.supportDistance = supportDistance; }
  void add(std::uint32_t id, const SculptStroke& s, double r) {
    if (r >= s.radius + margin_) {
      bound_.supportDistance = std::min(bound_.supportDistance, r - s.radius);
      return;
    }
    if (std::find(holding_.begin(), holding_.end(), id) != holding_.end()) return;
    holding_.push_back(id);
    bound_.lipschitz += std::abs(s.amplitude) * sculptKernelLipschitz(s.radius);
  }
  const SculptStepBound& bound() const { return bound_; }

 private:
  double margin_;
  SculptStepBound bound_;
  std::vector<std::uint32_t> holding_;
};

}  // namespace

void SculptIndex::accumulateCell(int x, int y, int z, const Vec3& p, const std::vector<SculptStroke>& strokes,
                                 const StepBoundSink& sink) const {
  const auto it = cells_.find(key(x, y, z));
  if (it == cells_.end()) return;
  for (const Entry& e : it->second) {
    Vec3 q;
    sink(e.stroke, segmentDistance(p, strokes[e.stroke], e.segment, q));
  }
}

SculptStepBound SculptIndex::stepBound(const Vec3& p, const std::vector<SculptStroke>& strokes, double gap) const {
  const Eigen::Vector3i c = cellOf(p);
  const Vec3 local = p - c.cast<double>() * cellSize_;
  const double wall = std::max(0.0, std::min(local.minCoeff(), (Vec3::Constant(cellSize_) - local).minCoeff()));

  // Supports listed in none of the visited cells lie outside them: at least as far as the
  // walls of p's cell (one cell visited) or one cell more (the 3x3x3 block).
  const auto pass = [&](bool block) {
    StepBoundAccumulator acc(holdMargin(), block ? cellSize_ + wall : wall);
    const StepBoundSink sink = [&](std::uint32_t id, double r) { acc.add(id, strokes[id], r); };
    for (const std::uint32_t id : large_) {
      const std::size_t segments = std::max<std::size_t>(1, strokes[id].pointsWorld.size() - 1);
      for (std::uint32_t k = 0; k < segments; ++k) {
        Vec3 q;
        acc.add(id, strokes[id], segmentDistance(p, strokes[id], k, q));
      }
    }
    if (!block) {
      accumulateCell(c.x(), c.y(), c.z(), p, strokes, sink);
    } else {
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) accumulateCell(c.x() + dx, c.y() + dy, c.z() + dz, p, strokes, sink);
    }
    return acc.bound();
  };
  // Most steps are limited by the level gap, not by the walls: p's own cell decides them.
  const SculptStepBound own = pass(false);
  if (gap / (1.0 + own.lipschitz) <= own.supportDistance) return own;
  return pass(true);
}

SculptStepBound SculptIndex::stepBoundBruteForce(const Vec3& p, const std::vector<SculptStroke>& strokes,
                                                 double holdMargin) {
  SculptStepBound b;
  b.supportDistance = std::numeric_limits<double>::infinity();
  for (const SculptStroke& s : strokes) {
    double best = std::numeric_limits<double>::infinity();
    const std::size_t segments = std::max<std::size_t>(1, s.pointsWorld.size() - 1);
    for (std::uint32_t k = 0; k < segments; ++k) {
      Vec3 q;
      best = std::min(best, segmentDistance(p, s, k, q));
    }
    if (best < s.radius + holdMargin)
      b.lipschitz += std::abs(s.amplitude) * sculptKernelLipschitz(s.radius);
    else
      b.supportDistance = std::min(b.supportDistance, best - s.radius);
  }
  return b;
}

}  // namespace overcoat
