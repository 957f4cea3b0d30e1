#pragma once
// The result of embedding one stroke (or one piece of a stroke split at an occluding
// contour): 3D points on their view rays, and what it took to get there.

#include <cstddef>
#include <vector>

#include "geometry/camera.h"
#include "embed/depth_optimizer.h"
#include "embed/initial_depth.h"
#include "embed/stroke_energy.h"

namespace overcoat {

// A point whose ray did not reach its level at initialisation (the report lists these).
struct DepthFallback {
  std::size_t point = 0;   // index into this piece's points
  DepthSource source = DepthSource::ClosestApproach;
  double residual = 0.0;   // |f - l| at the initial depth, field units
};

struct EmbeddedStroke {
  // Per point, in stroke order (refinement may have inserted points between input points).
  std::vector<Vec2> sPixels;        // image position, pixels: where the point projects
  std::vector<double> pressure;     // 0..1, interpolated for inserted points
  std::vector<long> inputIndex;     // index of the input point, or -1 for an inserted one
  std::vector<double> tRay;         // depth along problem.rays[i], world units
  std::vector<Vec3> pointsWorld;    // problem.rays[i].at(tRay[i])
  std::vector<double> widthWorld;   // widthPixels * pressure * world size of a pixel there

  StrokeProblem problem;            // rays, levels, weights: enough to re-optimise it
  double widthPixels = 1.0;

  std::vector<DepthFallback> fallbacks;
  std::size_t insertedPoints = 0;   // points refinement added to this piece
  DepthOptimizerResult optimization;
  std::size_t piece = 0;            // which piece of its input stroke, 0-based
  std::size_t pieceCount = 1;

  std::size_t size() const { return tRay.size(); }

  // Recomputes pointsWorld and widthWorld from tRay (after the depths changed).
  void updatePoints(const Camera& camera);
};

// All pieces of one input stroke, in stroke order.
struct StrokeEmbedding {
  std::vector<EmbeddedStroke> pieces;
  std::size_t splits = 0;       // occluding contours the stroke was split at (pieces - 1)
  bool anyHit = true;           // false when no ray reached its level: every depth is a fallback
};

}  // namespace overcoat
