#include "embed/stroke_refinement.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>

namespace overcoat {
namespace {

RefinementNode midpoint(const RefinementNode& a, const RefinementNode& b) {
  RefinementNode m;
  m.sPixels = 0.5 * (a.sPixels + b.sPixels);
  m.pressure = 0.5 * (a.pressure + b.pressure);
  m.levelOffset = 0.5 * (a.levelOffset + b.levelOffset);
  return m;
}

double length3(const RefinementNode& a, const RefinementNode& b) { return (b.pointWorld() - a.pointWorld()).norm(); }
double length2(const RefinementNode& a, const RefinementNode& b) { return (b.sPixels - a.sPixels).norm(); }

// What locating a depth jump found: the nodes to insert strictly between a and b, and the
// segment (counted from a = 0) where the depth jumps, if it does.
struct JumpSearch {
  std::vector<RefinementNode> inner;
  long jumpSegment = -1;  // -1: the segment shrank after all, no jump
  bool contour = false;   // both sides of the jump are on the level: an occluding contour
};

// Called when halving a -> b into a -> m -> b did not shrink it. The long half is bisected
// (down to contourPixels in 2D) towards where the depth jumps. At an occluding contour it
// never shrinks; on a steep but continuous stretch (grazing facets, a silhouette's
// square-root profile) it does. Only a jump between two rays that both reached the level
// is an occluding contour (paper Fig. 5: two parts of the isosurface); a jump to or between
// fallback depths (rays past a silhouette, whose closest approach to the level is flat and
// ill-defined) is not: only m is kept, and the long half holding the jump is not refined
// again, so no two points crowd onto one ray and the angle term can smooth it.
JumpSearch locateJump(const RefinementNode& a, const RefinementNode& b, RefinementNode m,
                      const NodeInitialiser& initialise, const RefinementOptions& options, std::size_t budget) {
  JumpSearch out;
  const double original = length3(a, b);
  const bool longIsLeft = length3(a, m) > length3(m, b);
  RefinementNode lo = longIsLeft ? a : m;
  RefinementNode hi = longIsLeft ? m : b;
  for (int it = 0; it < options.contourBisections; ++it) {
    if (length2(lo, hi) < 2.0 * options.contourPixels) break;
    RefinementNode q = midpoint(lo, hi);
    initialise(q);
    if (length3(lo, q) > length3(q, hi))
      hi = std::move(q);
    else
      lo = std::move(q);
  }
  out.inner.push_back(std::move(m));
  if (length3(lo, hi) <= 0.5 * original) return out;  // it shrank: refine on as usual
  out.jumpSegment = longIsLeft ? 0 : 1;               // the long half holds the jump
  out.contour = lo.depth.hit() && hi.depth.hit();
  if (!out.contour || budget < 3) return out;
  // Cut between the nodes either side of the contour; keep them (unless they are a, m or
  // b already) so each piece ends right at the contour.
  RefinementNode mid = std::move(out.inner.back());
  out.inner.clear();
  if (longIsLeft) {
    if (lo.sPixels != a.sPixels) out.inner.push_back(std::move(lo));
    out.jumpSegment = static_cast<long>(out.inner.size());
    if (hi.sPixels != mid.sPixels) out.inner.push_back(std::move(hi));
    out.inner.push_back(std::move(mid));
  } else {
    out.inner.push_back(std::move(mid));
    if (lo.sPixels != out.inner.back().sPixels) out.inner.push_back(std::move(lo));
    out.jumpSegment = static_cast<long>(out.inner.size());
    if (hi.sPixels != b.sPixels) out.inner.push_back(std::move(hi));
  }
  return out;
}

}  // namespace

RefinedStroke refineStroke(std::vector<RefinementNode> nodes, const Camera& camera, const NodeInitialiser& initialise,
                           const RefinementOptions& options) {
  RefinedStroke out;
  out.nodes = std::move(nodes);
  out.cutAfter.assign(out.nodes.empty() ? 0 : out.nodes.size() - 1, false);
  if (out.nodes.size() < 2) return out;
  // Segments across a depth jump that is not a contour: kept whole, never refined again.
  std::vector<bool> frozen(out.cutAfter.size(), false);

  // Typical (median) 2D spacing of the input points, pixels.
  double spacing = options.minSegmentPixels;
  {
    std::vector<double> gaps;
    for (std::size_t i = 0; i + 1 < out.nodes.size(); ++i) {
      const double g = length2(out.nodes[i], out.nodes[i + 1]);
      if (g >= options.minSegmentPixels) gaps.push_back(g);
    }
    if (!gaps.empty()) {
      std::nth_element(gaps.begin(), gaps.begin() + static_cast<long>(gaps.size() / 2), gaps.end());
      spacing = gaps[gaps.size() / 2];
    }
  }

  for (int pass = 0; pass < options.maxPasses; ++pass) {
    const std::size_t segments = out.nodes.size() - 1;
    std::vector<double> len3(segments), len2(segments);
    // The paper's target, "at most twice the shortest segment", taken as the least 3D
    // stretch (world units per pixel) times the input's typical 2D spacing: the same for an
    // evenly sampled input, but one near-duplicate input point (or the short segments
    // around a contour) does not demand that the whole stroke be sampled that finely.
    double leastStretch = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < segments; ++i) {
      len3[i] = length3(out.nodes[i], out.nodes[i + 1]);
      len2[i] = length2(out.nodes[i], out.nodes[i + 1]);
      if (!out.cutAfter[i] && !frozen[i] && len2[i] >= options.minSegmentPixels)
        leastStretch = std::min(leastStretch, len3[i] / len2[i]);
    }
    if (!std::isfinite(leastStretch)) break;
    const double shortest = leastStretch * spacing;

    // Which segments to halve this pass, within the point budget.
    std::vector<std::size_t> split;
    for (std::size_t i = 0; i < segments; ++i) {
      if (out.cutAfter[i] || frozen[i] || len2[i] < 2.0 * options.minSegmentPixels || len3[i] <= 2.0 * shortest)
        continue;
      const Vec3 mid = 0.5 * (out.nodes[i].pointWorld() + out.nodes[i + 1].pointWorld());
      if (len3[i] <= options.thresholdPixels * camera.worldPerPixel(mid)) continue;
      if (out.nodes.size() + split.size() >= options.maxPoints) {
        out.capped = true;
        break;
      }
      split.push_back(i);
    }
    if (split.empty()) break;

    std::vector<RefinementNode> mids(split.size());
    tbb::parallel_for(std::size_t(0), split.size(), [&](std::size_t j) {
      mids[j] = midpoint(out.nodes[split[j]], out.nodes[split[j] + 1]);
      initialise(mids[j]);
    });

    std::vector<RefinementNode> next;
    std::vector<bool> nextCut, nextFrozen;
    next.reserve(out.nodes.size() + split.size());
    std::size_t j = 0;
    for (std::size_t i = 0; i < segments; ++i) {
      next.push_back(std::move(out.nodes[i]));
      if (j >= split.size() || split[j] != i) {
        nextCut.push_back(out.cutAfter[i]);
        nextFrozen.push_back(frozen[i]);
        continue;
      }
      RefinementNode& m = mids[j++];
      const RefinementNode a = next.back();
      const RefinementNode& b = out.nodes[i + 1];
      const double shorter = std::min(length3(a, m), length3(m, b));
      if (shorter >= options.contourRatio * len3[i]) {
        next.push_back(std::move(m));
        nextCut.insert(nextCut.end(), {false, false});
        nextFrozen.insert(nextFrozen.end(), {false, false});
        ++out.inserted;
        continue;
      }
      // The segment did not shrink: find where its depth jumps; cut there at a contour.
      // Points the stroke will have without this search's extra ones (m is already counted).
      const std::size_t projected = next.size() + (segments - i) + (split.size() - j) + 1;
      const std::size_t budget = options.maxPoints > projected ? options.maxPoints - projected + 1 : 1;
      JumpSearch jump = locateJump(a, b, std::move(m), initialise, options, budget);
      for (std::size_t k = 0; k <= jump.inner.size(); ++k) {
        const bool here = static_cast<long>(k) == jump.jumpSegment;
        nextCut.push_back(here && jump.contour);
        nextFrozen.push_back(here && !jump.contour);
      }
      out.inserted += jump.inner.size();
      if (jump.contour) ++out.contours;
      for (RefinementNode& node : jump.inner) next.push_back(std::move(node));
    }
    next.push_back(std::move(out.nodes.back()));
    out.nodes = std::move(next);
    out.cutAfter = std::move(nextCut);
    frozen = std::move(nextFrozen);
    if (pass + 1 == options.maxPasses) out.capped = true;
  }
  return out;
}

}  // namespace overcoat
