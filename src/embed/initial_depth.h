#pragma once
// Initial depth of one stroke point along its view ray (paper 3.3.5): sphere tracing to the
// frontmost crossing of the target level, and a reasoned fallback for rays that never
// reach it (past the silhouette, or aimed away from the proxy).

#include "geometry/ray.h"
#include "field/sphere_trace.h"

namespace overcoat {

enum class DepthSource {
  Traced,           // sphere tracing hit the level
  Scanned,          // sphere tracing gave up (step cap); a scan of the ray found the crossing
  ClosestApproach,  // the ray never reaches the level: the depth where |f - l| is smallest
                    // (its closest approach to the level; direct projection would put it there)
  OutsideField,     // the same, for a ray that passes outside the box that holds the level
};

// "traced", "scanned", "closest_approach", "outside_field".
const char* depthSourceName(DepthSource source);

struct InitialDepthOptions {
  SphereTraceOptions trace;
  int scanSamples = 48;        // uniform samples along the ray for the fallback
  int refineIterations = 32;   // golden-section / bisection steps after the scan
};

struct InitialDepth {
  double tRay = 0.0;       // world units along the ray
  DepthSource source = DepthSource::Traced;
  double residual = 0.0;   // |f - level| at tRay, field units
  bool hit() const { return source == DepthSource::Traced || source == DepthSource::Scanned; }
};

// Depth along `ray` (in [tMinRay, ...)) of the frontmost crossing of f = level, or the
// fallback described by DepthSource. Never fails; bounded by the options' step caps.
InitialDepth initialDepth(const CanvasField& field, const Ray& ray, double level, double tMinRay,
                          const InitialDepthOptions& options = {});

// The interval of depths where the ray can meet the level (the field's box grown by
// |level| and a margin), clipped below at tMinRay; false when the ray misses it.
bool levelDepthRange(const CanvasField& field, const Ray& ray, double level, double tMinRay, double& tEnter,
                     double& tExit);

}  // namespace overcoat
