#include "embed/initial_depth.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace overcoat {

const char* depthSourceName(DepthSource source) {
  switch (source) {
    case DepthSource::Traced: return "traced";
    case DepthSource::Scanned: return "scanned";
    case DepthSource::ClosestApproach: return "closest_approach";
    case DepthSource::OutsideField: return "outside_field";
  }
  return "traced";
}

bool levelDepthRange(const CanvasField& field, const Ray& ray, double level, double tMinRay, double& tEnter,
                     double& tExit) {
  const Aabb box = field.bounds();
  const double margin = std::abs(level) + 0.05 * std::max(box.diagonal(), 1e-12);
  if (!rayBoxInterval(ray.origin, ray.direction, box.expanded(margin), tEnter, tExit)) return false;
  if (tExit < tMinRay) return false;
  tEnter = std::max(tEnter, tMinRay);
  return true;
}

InitialDepth initialDepth(const CanvasField& field, const Ray& ray, double level, double tMinRay,
                          const InitialDepthOptions& options) {
  InitialDepth out;
  const SphereTraceResult traced = field.traceLevel(ray.origin, ray.direction, level, tMinRay, options.trace);
  if (traced.hit()) {
    out.tRay = traced.t;
    out.residual = std::abs(traced.sample.value - level);
    return out;
  }

  // The ray never reached the level. Its closest approach to the level lies where it passes
  // nearest some point of the field's region (the proxy and every sculpt support), so within
  // half the region's diagonal of where it passes the region's centre.
  const Aabb box = field.bounds();
  const double reach = 0.5 * box.diagonal() * 1.05 + std::abs(level) + 1e-9;
  const double tCentre = (box.center() - ray.origin).dot(ray.direction);
  double tEnter = std::max(tMinRay, tCentre - reach);
  double tExit = std::max(tEnter, tCentre + reach);
  double levelEnter, levelExit;
  out.source = levelDepthRange(field, ray, level, tMinRay, levelEnter, levelExit) ? DepthSource::ClosestApproach
                                                                                  : DepthSource::OutsideField;

  // Scan the ray: the first sign change of f - level is a crossing the tracer did not reach;
  // otherwise keep the frontmost sample closest to the level.
  const int samples = std::max(options.scanSamples, 3);
  const double dt = std::max(tExit - tEnter, 0.0) / (samples - 1);
  FieldQueryHint hint;
  std::vector<double> gap(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k) {
    gap[static_cast<std::size_t>(k)] = field.sample(ray.at(tEnter + k * dt), &hint).value - level;
    if (k > 0 && (gap[k] <= 0.0) != (gap[k - 1] <= 0.0)) {
      double lo = tEnter + (k - 1) * dt, hi = tEnter + k * dt;
      const bool loBelow = gap[k - 1] <= 0.0;
      for (int it = 0; it < options.refineIterations; ++it) {
        const double mid = 0.5 * (lo + hi);
        ((field.sample(ray.at(mid), &hint).value - level <= 0.0) == loBelow ? lo : hi) = mid;
      }
      out.source = DepthSource::Scanned;
      out.tRay = 0.5 * (lo + hi);
      out.residual = std::abs(field.sample(ray.at(out.tRay)).value - level);
      return out;
    }
  }
  std::size_t best = 0;
  for (std::size_t k = 1; k < gap.size(); ++k)
    if (std::abs(gap[k]) < std::abs(gap[best])) best = k;

  // Golden-section search for the minimum of |f - l| in the bracket around the best sample.
  double a = tEnter + std::max<double>(static_cast<double>(best) - 1.0, 0.0) * dt;
  double b = tEnter + std::min<double>(static_cast<double>(best) + 1.0, samples - 1.0) * dt;
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  const auto g = [&](double t) { return std::abs(field.sample(ray.at(t), &hint).value - level); };
  double c = b - phi * (b - a), d = a + phi * (b - a);
  double gc = g(c), gd = g(d);
  for (int it = 0; it < options.refineIterations; ++it) {
    if (gc <= gd) {
      b = d;
      d = c;
      gd = gc;
      c = b - phi * (b - a);
      gc = g(c);
    } else {
      a = c;
      c = d;
      gc = gd;
      d = a + phi * (b - a);
      gd = g(d);
    }
  }
  out.tRay = 0.5 * (a + b);
  out.residual = g(out.tRay);
  if (std::abs(gap[best]) < out.residual) {  // the bracket's ends can beat its interior
    out.tRay = tEnter + static_cast<double>(best) * dt;
    out.residual = std::abs(gap[best]);
  }
  return out;
}

}  // namespace overcoat
