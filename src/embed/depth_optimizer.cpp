#include "embed/depth_optimizer.h"

#include <LBFGS.h>
#include <LBFGSpp/LineSearchNocedalWright.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "util/check.h"

namespace overcoat {
namespace {

// The solver's view: x = t / L, so the unknowns and E are unitless and the tolerances mean
// the same at every scale. The depth box [lo, hi] only keeps points in front of the camera
// and inside the field's region; plain L-BFGS does not know it, so outside the box E is
// continued to first order from the nearest point inside and a steep quadratic wall is
// added: E and its gradient stay continuous, and a minimum inside the box is unchanged.
// (LBFGS++'s bounded solver costs more per iteration: a hair, whose inner points need no
// field sample, spent most of its time in its subspace minimisation; docs/embedding.md.)
// Remembers the best point inside the box, because a line search that cannot make
// progress throws and its x is then a trial point.
class ScaledEnergy {
 public:
  ScaledEnergy(StrokeEnergy& energy, double lengthScale, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi)
      : energy_(energy), scale_(lengthScale), lo_(lo), hi_(hi) {}

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& grad) {
    ++evaluations_;
    // A step along a direction from a degenerate update (zero curvature: repeated points)
    // is not finite; the line search then backs off or fails, and the solve restarts.
    if (!x.allFinite()) {
      grad.setZero(x.size());
      return std::numeric_limits<double>::max();
    }
    inside_ = x.cwiseMax(lo_).cwiseMin(hi_);
    tScratch_ = inside_ * scale_;
    double e = energy_.evaluate(tScratch_, &grad);
    grad *= scale_;  // dE/dx = L dE/dt
    if (!std::isfinite(e)) return std::numeric_limits<double>::max();
    const bool isInside = inside_ == x;
    if (isInside && e < bestEnergy_) {
      bestEnergy_ = e;
      bestX_ = x;
    }
    if (!isInside) {
      const Eigen::VectorXd out = x - inside_;
      e += grad.dot(out) + kWall * out.squaredNorm();
      grad += 2.0 * kWall * out;
    }
    return e;
  }

  void beginIteration() { ++iterations_; }
  int iterations() const { return iterations_; }
  double bestEnergy() const { return bestEnergy_; }
  const Eigen::VectorXd& bestX() const { return bestX_; }
  std::size_t evaluations() const { return evaluations_; }

 private:
  static constexpr double kWall = 1e4;  // per (t/L)^2 outside the box
  StrokeEnergy& energy_;
  double scale_;
  const Eigen::VectorXd& lo_;
  const Eigen::VectorXd& hi_;
  Eigen::VectorXd inside_, tScratch_;
  Eigen::VectorXd bestX_;
  double bestEnergy_ = std::numeric_limits<double>::infinity();
  std::size_t evaluations_ = 0;
  int iterations_ = 0;
};

// LBFGS++'s strong-Wolfe line search, telling the objective when each one starts: one
// line search per L-BFGS iteration, so the count survives a solver that throws.
template <typename Scalar>
class CountingLineSearch {
 public:
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  template <typename Foo>
  static void LineSearch(Foo& f, Scalar& fx, Vector& x, Vector& grad, Scalar& step, const Vector& drt,
                         const Vector& xp, const LBFGSpp::LBFGSParam<Scalar>& param) {
    f.beginIteration();
    LBFGSpp::LineSearchNocedalWright<Scalar>::LineSearch(f, fx, x, grad, step, drt, xp, param);
  }
};

bool innerPointsUnweighted(const StrokeProblem& problem) {
  for (std::size_t i = 1; i + 1 < problem.size(); ++i)
    if (problem.levelWeights[i] != 0.0) return false;
  return true;
}

}  // namespace

DepthOptimizerResult optimizeDepths(const CanvasField& field, const StrokeProblem& problem, std::vector<double>& tRay,
                                    const DepthOptimizerOptions& options) {
  OVERCOAT_CHECK_EQ(tRay.size(), problem.size());
  DepthOptimizerResult result;
  const std::size_t n = problem.size();
  if (n == 0) {
    result.converged = true;
    return result;
  }
  const double L = problem.lengthScaleWorld;
  StrokeEnergy energy(field, problem);

  Eigen::VectorXd x(static_cast<Eigen::Index>(n)), lo(x.size()), hi(x.size());
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    lo[k] = problem.tMinRay / L;
    hi[k] = problem.tMaxRay / L;
    x[k] = std::clamp(tRay[i] / L, lo[k], hi[k]);
  }
  {
    Eigen::VectorXd t = x * L;
    energy.evaluate(t, nullptr, &result.initial);
  }

  if (options.maxIterations <= 0) {  // LBFGS++ would read 0 as "no cap"; here it means "do not optimise"
    result.final = result.initial;
    result.converged = true;
    result.note = "not optimised (maxIterations = 0)";
    result.fieldSamples = energy.fieldSamples();
    for (std::size_t i = 0; i < n; ++i) tRay[i] = x[static_cast<Eigen::Index>(i)] * L;
    return result;
  }

  LBFGSpp::LBFGSParam<double> param;
  param.m = options.history;
  param.epsilon = options.gradientTolerance;
  param.epsilon_rel = 0.0;
  param.past = innerPointsUnweighted(problem) ? options.chainPastIterations : options.pastIterations;
  param.delta = options.relativeDecrease;
  param.max_iterations = options.maxIterations;
  param.max_linesearch = options.maxLineSearch;
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_STRONG_WOLFE;
  LBFGSpp::LBFGSSolver<double, CountingLineSearch> solver(param);
  ScaledEnergy objective(energy, L, lo, hi);

  // A line search that cannot decrease E (LBFGS++ throws) is usually the field's noise
  // floor, or a kink of a faceted proxy's distance: restart from the best point with a fresh
  // Hessian estimate, a few times, within the iteration cap.
  for (int attempt = 0;; ++attempt) {
    double fx = 0.0;
    param.max_iterations = std::max(options.maxIterations - objective.iterations(), 1);
    try {
      solver.minimize(objective, x, fx);
      result.converged = objective.iterations() < options.maxIterations;
      result.note = result.converged ? "" : "iteration cap reached";
      break;
    } catch (const std::exception& e) {
      result.note = std::string("line search stopped: ") + e.what();
      if (objective.bestX().size() == x.size()) x = objective.bestX();
      if (attempt >= options.restarts || objective.iterations() >= options.maxIterations) break;
    }
  }
  result.iterations = objective.iterations();
  result.evaluations = objective.evaluations();
  if (objective.bestX().size() == x.size()) x = objective.bestX();
  x = x.cwiseMax(lo).cwiseMin(hi);

  Eigen::VectorXd t = x * L;
  energy.evaluate(t, nullptr, &result.final);
  for (std::size_t i = 0; i < n; ++i) tRay[i] = t[static_cast<Eigen::Index>(i)];
  result.fieldSamples = energy.fieldSamples();
  return result;
}

namespace {

constexpr std::size_t kCoarseStride = 2;
constexpr std::size_t kCoarseMinPoints = 16;  // below this the chain is solved directly

}  // namespace

namespace {

// The angle term couples neighbours only, so on a chain of n points L-BFGS needs of the
// order of n iterations to bend the whole stroke (measured on a 100-point hair: still moving
// 5 voxels between 200 and 2,000 iterations). The coarse chain gets the overall bend right;
// the fine solve then only smooths the short wavelengths, which converge quickly.
// The recursion of optimizeDepthsCoarseToFine: its result's `initial` is the fine level's
// start, the depths interpolated from the coarse solve.
DepthOptimizerResult coarseToFine(const CanvasField& field, const StrokeProblem& problem, std::vector<double>& tRay,
                                  const DepthOptimizerOptions& options) {
  const std::size_t n = problem.size();
  if (n < kCoarseMinPoints || options.maxIterations <= 0 || !innerPointsUnweighted(problem))
    return optimizeDepths(field, problem, tRay, options);

  // Every kCoarseStride-th point, and the last.
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < n; i += kCoarseStride) keep.push_back(i);
  if (keep.back() != n - 1) keep.push_back(n - 1);
  StrokeProblem coarse;
  coarse.weights = problem.weights;
  // Segments k times longer: sum |dp|^2 grows about k-fold, sum (1 - cos)^2 of k-fold turns
  // about k^3-fold; rescaled so the coarse chain balances the terms as the fine one does.
  const double k = static_cast<double>(kCoarseStride);
  coarse.weights.length /= k;
  coarse.weights.angle /= k * k * k;
  coarse.fixedPointWorld = problem.fixedPointWorld;
  coarse.lengthScaleWorld = problem.lengthScaleWorld;
  coarse.tMinRay = problem.tMinRay;
  coarse.tMaxRay = problem.tMaxRay;
  std::vector<double> coarseT;
  for (const std::size_t i : keep) {
    coarse.rays.push_back(problem.rays[i]);
    coarse.targetLevels.push_back(problem.targetLevels[i]);
    coarse.levelWeights.push_back(problem.levelWeights[i]);
    coarseT.push_back(tRay[i]);
  }
  const DepthOptimizerResult coarseResult = coarseToFine(field, coarse, coarseT, options);

  // Depths between kept points linear in the index (neighbouring rays are nearly parallel).
  for (std::size_t c = 0; c + 1 < keep.size(); ++c)
    for (std::size_t i = keep[c]; i <= keep[c + 1]; ++i) {
      const double u = static_cast<double>(i - keep[c]) / static_cast<double>(keep[c + 1] - keep[c]);
      tRay[i] = (1.0 - u) * coarseT[c] + u * coarseT[c + 1];
    }
  DepthOptimizerResult result = optimizeDepths(field, problem, tRay, options);
  result.iterations += coarseResult.iterations;
  result.evaluations += coarseResult.evaluations;
  result.fieldSamples += coarseResult.fieldSamples;
  return result;
}

}  // namespace

DepthOptimizerResult optimizeDepthsCoarseToFine(const CanvasField& field, const StrokeProblem& problem,
                                                std::vector<double>& tRay, const DepthOptimizerOptions& options) {
  if (problem.size() < kCoarseMinPoints || options.maxIterations <= 0 || !innerPointsUnweighted(problem))
    return optimizeDepths(field, problem, tRay, options);
  // `initial` is the energy at the caller's depths, as for optimizeDepths (the fine level
  // alone starts from the coarse solve's, which hid most of the improvement in reports).
  std::vector<double> start = tRay;
  DepthOptimizerOptions evaluateOnly = options;
  evaluateOnly.maxIterations = 0;
  const DepthOptimizerResult atStart = optimizeDepths(field, problem, start, evaluateOnly);
  DepthOptimizerResult result = coarseToFine(field, problem, tRay, options);
  result.initial = atStart.initial;
  result.fieldSamples += atStart.fieldSamples;
  return result;
}

}  // namespace overcoat
