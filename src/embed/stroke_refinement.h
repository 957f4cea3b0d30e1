#pragma once
// Refinement of a level-set stroke after initialisation, and detection of occluding
// contours (paper 3.3.5, Fig. 5).
//
// Points are inserted halfway (in 2D) into segments longer in 3D than twice the stroke's
// shortest segment, until none is. A segment that crosses an occluding contour cannot
// shrink: one half stays as long as the whole, the other vanishes. When the shorter half is
// under contourRatio (0.1) of the original, the long half is bisected further so its ends
// converge onto the two sides of the contour; if it still has not shrunk to half the
// original, the stroke is cut there. (A steep but continuous stretch, such as the grazing
// facets near a silhouette, shrinks under that bisection and is refined, not cut.)

#include <cstddef>
#include <functional>
#include <vector>

#include "geometry/camera.h"
#include "embed/initial_depth.h"

namespace overcoat {

struct RefinementNode {
  Vec2 sPixels = Vec2::Zero();  // image position, pixels
  double pressure = 1.0;
  double levelOffset = 0.0;     // jitter offset of this point's level, field units
  long inputIndex = -1;         // index of the input point, -1 for an inserted one
  Ray ray;                      // filled by the initialiser
  InitialDepth depth;           // filled by the initialiser

  Vec3 pointWorld() const { return ray.at(depth.tRay); }
};

struct RefinementOptions {
  double minSegmentPixels = 0.25;  // never split a segment shorter than twice this (2D)
  double thresholdPixels = 1.0;    // a segment shorter in 3D than this many pixel
                                   // footprints is fine as it is (the paper's threshold)
  std::size_t maxPoints = 4096;    // stop inserting at this many points
  int maxPasses = 24;              // halving passes over the whole stroke
  double contourRatio = 0.1;       // paper: shorter half / original below this: a contour
  int contourBisections = 40;      // further halvings of the long half to locate it
  double contourPixels = 1e-4;     // ... until it is this short in 2D
};

struct RefinedStroke {
  std::vector<RefinementNode> nodes;
  std::vector<bool> cutAfter;      // cutAfter[i]: segment i -> i+1 crosses an occluding contour
  std::size_t inserted = 0;
  std::size_t contours = 0;
  bool capped = false;             // maxPoints or maxPasses stopped it before it converged
};

// Initialises a node in place: sets ray and depth from sPixels and levelOffset.
using NodeInitialiser = std::function<void(RefinementNode&)>;

// Refines initialised nodes (in stroke order). `initialise` must be callable from several
// threads at once. Bounded by the options' caps; never fails.
RefinedStroke refineStroke(std::vector<RefinementNode> nodes, const Camera& camera, const NodeInitialiser& initialise,
                           const RefinementOptions& options = {});

}  // namespace overcoat
