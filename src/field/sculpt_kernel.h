#pragma once
// The sculpt contribution C(r, R) of paper eq. 5 (Wyvill et al. 1986) and its derivative.

namespace overcoat {

// C(r, R) = 2 r^3/R^3 - 3 r^2/R^2 + 1 for r < R, else 0. r, R in world units, R > 0.
inline double sculptKernel(double r, double R) {
  if (r >= R) return 0.0;
  const double u = r / R;
  return (2.0 * u - 3.0) * u * u + 1.0;
}

// dC/dr = 6 r^2/R^3 - 6 r/R^2 for r < R, else 0 (paper eq. 8 without dr/dx). Per world unit.
inline double sculptKernelDerivative(double r, double R) {
  if (r >= R) return 0.0;
  const double u = r / R;
  return 6.0 * u * (u - 1.0) / R;
}

// max |dC/dr| = 3 / (2R), reached at r = R/2: the kernel's Lipschitz constant (eq. 9).
inline double sculptKernelLipschitz(double R) { return 1.5 / R; }

// The largest |K| the sculpt tool gives a kernel of radius R, per unit of R: its slope
// |K| 3/(2R) stays at 0.9, below the proxy distance's unit slope, so one kernel cannot fold
// the field (a second sheet of a level below a bump or above a dent) and eq. 9's steps stay
// at least a tenth of the plain distance's. Heights up to about 0.39 R get exactly their K.
inline constexpr double kMaxSculptAmplitudePerRadius = 0.6;
// The height that K lifts a unit-slope surface to (s = 0.6 C(s): s = 0.39), per unit of R.
inline constexpr double kMaxExactSculptHeightPerRadius = 0.39;

}  // namespace overcoat
