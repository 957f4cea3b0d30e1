#pragma once
// The exact canvas field of one proxy: f(x) = f_P(x) - sum_j K_j C(r_j(x), R_j)
// (paper eqs. 6-8), evaluated analytically on every query. This is the truth the cache is
// checked against.

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "field/canvas_field.h"
#include "field/mesh_distance.h"
#include "field/sculpt_index.h"

namespace overcoat {

class ProxyField final : public CanvasField {
 public:
  // Takes the (validated, outward) proxy mesh in world units.
  explicit ProxyField(TriangleMesh mesh);

  FieldSample sample(const Vec3& pWorld, FieldQueryHint* hint = nullptr) const override;
  double levelDistanceBound(const Vec3& pWorld, double level, const FieldSample& s) const override;
  Aabb bounds() const override;

  // The proxy's own signed distance f_P, without sculpting.
  FieldSample sampleProxy(const Vec3& pWorld, FieldQueryHint* hint = nullptr) const;

  // K for a stroke whose surface should move by heightWorld along the gradient: the mean over
  // the centerline points of f(p + height * g/|g|) - f(p), measured on the current field
  // (DESIGN.md §2). Negative height gives an inward (negative) amplitude.
  double amplitudeForHeight(const std::vector<Vec3>& centerlineWorld, double heightWorld) const;

  // Appends a sculpt stroke; returns its index. Throws ArgumentError on a bad stroke.
  std::size_t addSculpt(SculptStroke stroke);
  // Removes the last sculpt stroke (undo); returns it.
  SculptStroke removeLastSculpt();
  const std::vector<SculptStroke>& sculpts() const { return sculpts_; }
  // One serial per sculpt stroke, unique over this field's life: what a cache compares to
  // tell which strokes it has applied.
  const std::vector<std::uint64_t>& sculptSerials() const { return serials_; }
  // Changes with every addSculpt and removeLastSculpt: a cache that saw another revision is stale.
  std::uint64_t revision() const { return revision_.load(std::memory_order_acquire); }
  // The index over sculpts(), keyed by position in it.
  const SculptIndex& sculptIndex() const { return index_; }

  const MeshDistance& meshDistance() const { return *distance_; }

 private:
  void reindex();

  std::unique_ptr<MeshDistance> distance_;
  std::vector<SculptStroke> sculpts_;
  std::vector<std::uint64_t> serials_;
  std::uint64_t nextSerial_ = 1;
  std::atomic<std::uint64_t> revision_{0};
  SculptIndex index_;
  Aabb sculptBounds_;
  std::size_t indexedAtFit_ = 0;  // stroke count when the grid's cell size was last fitted
};

}  // namespace overcoat
