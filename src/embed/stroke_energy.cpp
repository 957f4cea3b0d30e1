#include "embed/stroke_energy.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>

#include "util/check.h"

namespace overcoat {
namespace {

// Points sampled per task: below this a parallel loop costs more than it saves.
constexpr std::size_t kParallelGrain = 16;

}  // namespace

StrokeEnergy::StrokeEnergy(const CanvasField& field, const StrokeProblem& problem)
    : field_(field), problem_(problem), hints_(problem.size()), points_(problem.size()),
      values_(problem.size()), gradWorld_(problem.size()) {
  OVERCOAT_CHECK_EQ(problem.targetLevels.size(), problem.size());
  OVERCOAT_CHECK_EQ(problem.levelWeights.size(), problem.size());
  OVERCOAT_CHECK(problem.lengthScaleWorld > 0.0);
}

double StrokeEnergy::evaluate(const Eigen::VectorXd& t, Eigen::VectorXd* gradient, EnergyTerms* terms) {
  const std::size_t n = problem_.size();
  OVERCOAT_CHECK_EQ(static_cast<std::size_t>(t.size()), n);
  const double invL = 1.0 / problem_.lengthScaleWorld;
  const EnergyWeights& w = problem_.weights;

  for (std::size_t i = 0; i < n; ++i) {
    points_[i] = problem_.rays[i].at(t[static_cast<Eigen::Index>(i)]);
    gradWorld_[i].setZero();
  }

  // Level distance (eq. 1). Only points with a level weight need the field.
  double eLevel = 0.0;
  if (w.level != 0.0) {
    const auto sampleRange = [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        if (problem_.levelWeights[i] != 0.0) values_[i] = field_.sample(points_[i], &hints_[i]);
    };
    if (n >= 2 * kParallelGrain) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kParallelGrain),
                        [&](const tbb::blocked_range<std::size_t>& r) { sampleRange(r.begin(), r.end()); });
    } else {
      sampleRange(0, n);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double lw = problem_.levelWeights[i];
      if (lw == 0.0) continue;
      ++samples_;
      const double r = (values_[i].value - problem_.targetLevels[i]) * invL;
      eLevel += lw * r * r;
      // d/dp of lw r^2 = 2 lw r grad f / L.
      gradWorld_[i] += (w.level * 2.0 * lw * r * invL) * values_[i].gradient;
    }
  }

  // Angle (eq. 2) over the chain q_0 (fixed, optional), p_1 .. p_n.
  double eAngle = 0.0;
  if (w.angle != 0.0 && n >= 1) {
    const bool fixed = problem_.fixedPointWorld.has_value();
    const std::size_t chain = n + (fixed ? 1 : 0);
    const auto chainPoint = [&](std::size_t k) -> const Vec3& {
      return fixed ? (k == 0 ? *problem_.fixedPointWorld : points_[k - 1]) : points_[k];
    };
    // Adds g to dE/dq_k; the fixed point has no unknown.
    const auto addChainGrad = [&](std::size_t k, const Vec3& g) {
      if (fixed) {
        if (k > 0) gradWorld_[k - 1] += g;
      } else {
        gradWorld_[k] += g;
      }
    };
    // A segment shorter than this has no direction: its angle terms are left out.
    const double tiny = 1e-12 * problem_.lengthScaleWorld;
    for (std::size_t k = 0; k + 2 < chain; ++k) {
      const Vec3 ea = chainPoint(k + 1) - chainPoint(k);
      const Vec3 eb = chainPoint(k + 2) - chainPoint(k + 1);
      const double la = ea.norm(), lb = eb.norm();
      if (la < tiny || lb < tiny) continue;
      const Vec3 ua = ea / la, ub = eb / lb;
      const double c = ua.dot(ub);
      const double oneMinus = 1.0 - c;
      eAngle += oneMinus * oneMinus;
      // dE/dc = -2 (1 - c); dc/de_a = (u_b - c u_a) / |e_a|; dc/de_b = (u_a - c u_b) / |e_b|.
      const double dEdc = -2.0 * oneMinus * w.angle;
      const Vec3 gA = dEdc * (ub - c * ua) / la;
      const Vec3 gB = dEdc * (ua - c * ub) / lb;
      addChainGrad(k + 1, gA);
      addChainGrad(k, -gA);
      addChainGrad(k + 2, gB);
      addChainGrad(k + 1, -gB);
    }
  }

  // Arc length (eq. 3) over p_1 .. p_n; the fixed point is not part of the stroke.
  double eLength = 0.0;
  if (w.length != 0.0) {
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const Vec3 e = (points_[i + 1] - points_[i]) * invL;
      eLength += e.squaredNorm();
      const Vec3 g = (w.length * 2.0 * invL) * e;
      gradWorld_[i + 1] += g;
      gradWorld_[i] -= g;
    }
  }

  const double total = w.level * eLevel + w.angle * eAngle + w.length * eLength;
  if (gradient) {
    gradient->resize(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i)
      (*gradient)[static_cast<Eigen::Index>(i)] = gradWorld_[i].dot(problem_.rays[i].direction);
  }
  if (terms) *terms = {eLevel, eAngle, eLength, total};
  return total;
}

}  // namespace overcoat
