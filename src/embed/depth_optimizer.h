#pragma once
// Minimises the stroke energy over the ray depths with L-BFGS (LBFGS++, paper 3.3.2). A box
// keeps every depth in front of the camera and inside the field's region, so a stroke can
// never flip behind the eye or run off to infinity (depth_optimizer.cpp: how L-BFGS is
// kept inside it).

#include <string>
#include <vector>

#include "embed/stroke_energy.h"

namespace overcoat {

struct DepthOptimizerOptions {
  int maxIterations = 2000;      // L-BFGS iterations (each one line search); coarse to fine: per level.
                                 // High, so that solves converge: an unconverged one ends wherever
                                 // the cap finds it (docs/embedding.md)
  int maxLineSearch = 20;        // energy evaluations per line search
  int history = 8;               // L-BFGS corrections kept (coarse to fine, 20 cost a hair 1.9x the time
                                 // for a 0.7% lower E; plain, 6 converged slowly: docs/embedding.md)
  double gradientTolerance = 1e-7;  // stop when |dE/d(t/L)| (2-norm) falls below this
  int restarts = 3;              // fresh starts after a line search fails
  int pastIterations = 3;        // stop when E fell by less than relativeDecrease (relative to
  double relativeDecrease = 1e-7;   //   max(1, E)) over this many iterations (1e-9 tripled the
                                    //   time of a feather for a 1% lower E: docs/embedding.md)
  int chainPastIterations = 10;  // the same for problems whose inner points carry no level weight
                                 // (hair, feather): near a straight chain eq. 2 is flat, and 3
                                 // stopped them while they still moved by voxels
};

struct DepthOptimizerResult {
  int iterations = 0;             // L-BFGS iterations
  std::size_t evaluations = 0;    // energy (and gradient) evaluations
  std::size_t fieldSamples = 0;
  EnergyTerms initial;            // at the starting depths
  EnergyTerms final;              // at the returned depths
  bool converged = false;         // a convergence test stopped it (not the caps or a failure)
  std::string note;               // why it stopped early, when it did (empty otherwise)
};

// Optimises tRay (world units, one per point; in: start, out: the lowest-energy depths
// seen) on `field`. Never throws for a numerical failure: it keeps the best point found and
// says why in `note`.
DepthOptimizerResult optimizeDepths(const CanvasField& field, const StrokeProblem& problem, std::vector<double>& tRay,
                                    const DepthOptimizerOptions& options = {});

// Same, coarse to fine, for strokes whose inner points have no level weight (hair and
// feather, where only the angle and length terms hold the inner points): every
// kCoarseStride-th point is solved first (recursively), the depths are interpolated back,
// and the full problem starts from there. Other strokes go to optimizeDepths directly.
// iterations, evaluations and fieldSamples count every level; initial is the energy at the
// depths passed in.
DepthOptimizerResult optimizeDepthsCoarseToFine(const CanvasField& field, const StrokeProblem& problem,
                                                std::vector<double>& tRay, const DepthOptimizerOptions& options = {});

}  // namespace overcoat
