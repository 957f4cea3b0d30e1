#pragma once
// The embedding objective of paper eqs. 1-4 over the ray depths t_i, with its analytic
// gradient (dp_i/dt_i = d_i, df(p_i)/dt_i = grad f . d_i, paper 3.3.4).
//
//   E = w_level  sum_i lw_i ((f(p_i) - l_i) / L)^2                      (eq. 1)
//     + w_angle  sum_i (1 - u_i . u_{i+1})^2,  u_i the unit segments    (eq. 2)
//     + w_length sum_i (|p_{i+1} - p_i| / L)^2                          (eq. 3)
//
// L is a length scale (world units) that makes E unitless, so the paper's weights mean the
// same for a proxy modelled in millimetres or in metres; L = 1 is the paper's formula
// exactly. lw_i is a per-point level weight (hair/feather: 1 at the ends, 0 inside). An
// optional fixed point q_0 before p_1 (hair/feather) takes part in the angle term only.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "embed/embed_tool.h"
#include "geometry/ray.h"
#include "field/canvas_field.h"

namespace overcoat {

// Everything fixed while the depths are optimised.
struct StrokeProblem {
  std::vector<Ray> rays;              // one per stroke point
  std::vector<double> targetLevels;   // l_i, field units
  std::vector<double> levelWeights;   // lw_i, multiplies w_level
  EnergyWeights weights;
  std::optional<Vec3> fixedPointWorld;  // q_0, the artificial point before p_1
  double lengthScaleWorld = 1.0;      // L, > 0
  double tMinRay = 0.0;               // depths are kept in [tMinRay, tMaxRay] (world units)
  double tMaxRay = 1e30;

  std::size_t size() const { return rays.size(); }
};

// The unweighted terms of eq. 4 and their weighted sum.
struct EnergyTerms {
  double level = 0.0;
  double angle = 0.0;
  double length = 0.0;
  double total = 0.0;  // w_level * level + w_angle * angle + w_length * length
};

// Evaluates E and dE/dt on one field. Keeps one field query hint per point (successive
// evaluations move points little), so it is not thread-safe: one per optimisation.
class StrokeEnergy {
 public:
  // The field and problem must outlive the energy.
  StrokeEnergy(const CanvasField& field, const StrokeProblem& problem);

  // E at depths tRay (world units, one per point); writes dE/dt (per world unit) into
  // gradient when it is non-null, the terms into terms when non-null.
  double evaluate(const Eigen::VectorXd& tRay, Eigen::VectorXd* gradient, EnergyTerms* terms = nullptr);

  // Number of field samples taken so far.
  std::size_t fieldSamples() const { return samples_; }

 private:
  const CanvasField& field_;
  const StrokeProblem& problem_;
  std::vector<FieldQueryHint> hints_;
  std::vector<Vec3> points_;        // scratch: p_i
  std::vector<FieldSample> values_; // scratch: f(p_i)
  std::vector<Vec3> gradWorld_;     // scratch: dE/dp_i
  std::size_t samples_ = 0;
};

}  // namespace overcoat
