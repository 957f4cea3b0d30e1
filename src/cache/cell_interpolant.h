#pragma once
// What the cache stores per voxel and how a cell is interpolated from its eight corners.
//
// Each voxel holds the field F and its gradient in fixed point (integers): a sculpt kernel is
// added as integers and taken back (undo) as the same integers, so values never depend on
// the order of fills and sculpts, and undo restores them bit for bit.
//
// The interpolant is trilinear over corner values corrected by the corner gradients,
// V(p) = sum_i w_i(p) (F_i + 1/2 G_i . (p - x_i)), which reproduces every quadratic exactly:
// on a sculpt kernel of radius 5 voxels and height 0.4 R it has p99 error 0.013 voxel where
// plain trilinear has 0.13 (measured on 200,000 random points in the support).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "field/field_sample.h"

namespace overcoat {

struct VoxelSample {
  std::int32_t value;        // F, in valueQuantum steps
  std::int32_t gradient[3];  // grad F, in gradientQuantum steps
};
static_assert(sizeof(VoxelSample) == 16);

// Fixed-point scales: values in steps of h / 2^16 (range +-32,768 voxels), gradients in
// steps of 2^-16 (range +-32,768).
struct FixedPoint {
  double valueQuantum = 1.0;  // world units per step
  static constexpr double kGradientQuantum = 1.0 / 65536.0;

  // Round half to even, as std::nearbyint in the default rounding mode, without its call
  // (baseline x86-64 has no rounding instruction): within +-2^51, adding and subtracting
  // 1.5 * 2^52 leaves the nearest integer.
  static std::int32_t round(double x) {
    constexpr double kShift = 6755399441055744.0;
    const double clamped = std::clamp(x, -2147483647.0, 2147483647.0);
    return static_cast<std::int32_t>((clamped + kShift) - kShift);
  }
  std::int32_t value(double v) const { return round(v / valueQuantum); }
  static std::int32_t gradient(double g) { return round(g / kGradientQuantum); }
};

// Value and gradient of the corrected interpolant at fractions t of the cell whose corners
// are c[dx*4 + dy*2 + dz] (h: voxel size, world units).
inline FieldSample interpolateCell(const VoxelSample* const c[8], const double t[3], double h,
                                   const FixedPoint& fixed) {
  double a[8];
  double gAvg[3] = {0.0, 0.0, 0.0};
  const double tx = t[0], ty = t[1], tz = t[2];
  const double wx[2] = {1.0 - tx, tx}, wy[2] = {1.0 - ty, ty}, wz[2] = {1.0 - tz, tz};
  const double halfH = 0.5 * h * FixedPoint::kGradientQuantum;
  for (int n = 0; n < 8; ++n) {
    const int dx = n >> 2, dy = (n >> 1) & 1, dz = n & 1;
    const VoxelSample& s = *c[n];
    a[n] = s.value * fixed.valueQuantum +
           halfH * (s.gradient[0] * (tx - dx) + s.gradient[1] * (ty - dy) + s.gradient[2] * (tz - dz));
    const double w = wx[dx] * wy[dy] * wz[dz];
    gAvg[0] += w * s.gradient[0];
    gAvg[1] += w * s.gradient[1];
    gAvg[2] += w * s.gradient[2];
  }
  const double invH = 1.0 / h;
  const double d00 = a[1] - a[0], d01 = a[3] - a[2], d10 = a[5] - a[4], d11 = a[7] - a[6];
  const double c00 = a[0] + tz * d00, c01 = a[2] + tz * d01, c10 = a[4] + tz * d10, c11 = a[6] + tz * d11;
  const double c0 = c00 + ty * (c01 - c00), c1 = c10 + ty * (c11 - c10);
  const double dz0 = d00 + ty * (d01 - d00), dz1 = d10 + ty * (d11 - d10);
  const double halfQ = 0.5 * FixedPoint::kGradientQuantum;
  FieldSample out;
  out.value = c0 + tx * (c1 - c0);
  out.gradient = Vec3((c1 - c0) * invH + halfQ * gAvg[0],
                      ((1.0 - tx) * (c01 - c00) + tx * (c11 - c10)) * invH + halfQ * gAvg[1],
                      (dz0 + tx * (dz1 - dz0)) * invH + halfQ * gAvg[2]);
  return out;
}

// An upper bound on |grad V| anywhere in the cell (unitless): sqrt(3) D + 3.5 M, with D the
// largest corner difference along an edge over h and M the largest corner gradient. Each axis
// slope of V is a blend of edge differences of F_i + 1/2 G_i . (p - x_i), each at most
// D + sqrt(3) M, plus half a blend of the G_i.
inline double cellLipschitz(const VoxelSample* const c[8], double h, const FixedPoint& fixed) {
  static constexpr int kEdges[12][2] = {{0, 4}, {1, 5}, {2, 6}, {3, 7}, {0, 2}, {1, 3},
                                        {4, 6}, {5, 7}, {0, 1}, {2, 3}, {4, 5}, {6, 7}};
  std::int64_t d = 0;
  for (const auto& e : kEdges) d = std::max<std::int64_t>(d, std::abs(std::int64_t(c[e[0]]->value) - c[e[1]]->value));
  double m2 = 0.0;
  for (int n = 0; n < 8; ++n) {
    const double gx = c[n]->gradient[0], gy = c[n]->gradient[1], gz = c[n]->gradient[2];
    m2 = std::max(m2, gx * gx + gy * gy + gz * gz);
  }
  return 1.7320508075688772 * double(d) * fixed.valueQuantum / h + 3.5 * std::sqrt(m2) * FixedPoint::kGradientQuantum;
}

// A unit vector packed in 30 bits (10 per axis): the proxy's own gradient grad f_P at a voxel,
// kept for the feature test only.
inline std::uint32_t packUnitVector(const Vec3& n) {
  const auto q = [](double x) { return static_cast<std::uint32_t>(std::lround((std::clamp(x, -1.0, 1.0) + 1.0) * 511.5)); };
  return (q(n.x()) << 20) | (q(n.y()) << 10) | q(n.z());
}
inline Vec3 unpackUnitVector(std::uint32_t p) {
  const auto d = [](std::uint32_t v) { return double(v & 1023u) / 511.5 - 1.0; };
  return Vec3(d(p >> 20), d(p >> 10), d(p));
}

// Does the proxy distance f_P interpolate within `limit` (voxels) over the cell? Judged from the
// corners' grad f_P: across a crease of f_P (a sharp proxy edge, the medial axis) they differ
// by the crease's angle, over smooth curvature by about sqrt(3) h / radius. Interpolation across
// a gradient jump J errs by up to about J h / 4, so corners differing from their mean by more
// than 2 limit / sqrt(3) mark the cell for the exact field. A feature that all eight corners
// miss goes unseen.
inline bool cellIsSmooth(const std::uint32_t normals[8], double limitVoxels) {
  Vec3 n[8], mean = Vec3::Zero();
  for (int k = 0; k < 8; ++k) {
    n[k] = unpackUnitVector(normals[k]);
    mean += n[k];
  }
  mean *= 0.125;
  const double allowed = 2.0 * limitVoxels / 1.7320508075688772;
  for (int k = 0; k < 8; ++k)
    if ((n[k] - mean).squaredNorm() > allowed * allowed) return false;
  return true;
}

}  // namespace overcoat
