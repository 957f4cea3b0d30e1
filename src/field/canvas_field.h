#pragma once
// The one interface every field consumer goes through (tracer, embedder, preview).
// The exact field (ProxyField) and the sparse cache (FieldCache) both implement it.

#include <cstdint>
#include <limits>
#include <vector>

#include "field/field_sample.h"
#include "field/level_trace.h"
#include "geometry/aabb.h"

namespace overcoat {

// Caller-owned coherence state for a run of nearby queries from one thread (successive
// sphere-tracing steps, optimizer iterations). The field reads it to seed its search with
// a known upper bound and writes the new state back. Never share one between threads.
struct FieldQueryHint {
  Vec3 lastPointWorld = Vec3::Zero();
  double lastUnsignedDistance = std::numeric_limits<double>::infinity();  // to the proxy mesh
  std::uint32_t lastTriangle = 0;  // closest proxy triangle of the last query
  bool valid = false;
};

class CanvasField {
 public:
  virtual ~CanvasField() = default;

  // Value and gradient at pWorld (world units). `hint` may be null. Thread-safe.
  virtual FieldSample sample(const Vec3& pWorld, FieldQueryHint* hint = nullptr) const = 0;

  // Samples every point, in parallel. out is resized to pointsWorld.size().
  virtual void sampleBatch(const std::vector<Vec3>& pointsWorld, std::vector<FieldSample>& out) const;

  // Lower bound (world units) on the distance from pWorld to the level set f = level, given
  // s = sample(pWorld): the safe sphere-tracing step of paper eq. 9.
  virtual double levelDistanceBound(const Vec3& pWorld, double level, const FieldSample& s) const = 0;

  // Region holding the proxy and all sculpt supports (world units).
  virtual Aabb bounds() const = 0;

  // The frontmost crossing of f = level along originWorld + t directionUnit for t >= tMin
  // (world units; directionUnit unit length). The default sphere-traces with
  // levelDistanceBound (paper eq. 9, sphereTrace); a field with a faster safe walk overrides it.
  virtual SphereTraceResult traceLevel(const Vec3& originWorld, const Vec3& directionUnit, double level,
                                       double tMin, const SphereTraceOptions& options) const;
};

}  // namespace overcoat
