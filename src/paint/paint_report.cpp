#include "paint/paint_report.h"

namespace overcoat {
namespace {

nlohmann::json termsJson(const EnergyTerms& t) {
  return {{"total", t.total}, {"level", t.level}, {"angle", t.angle}, {"length", t.length}};
}

}  // namespace

nlohmann::json fieldCacheStatsToJson(const FieldCacheStats& s) {
  return {{"voxels_filled", s.voxelsFilled},
          {"leaves_allocated", s.leavesAllocated},
          {"leaves_resident", s.leavesResident},
          {"leaves_evicted", s.leavesEvicted},
          {"leaves_invalidated", s.leavesInvalidated},
          {"sculpt_kernels_applied", s.sculptKernelsApplied},
          {"sculpt_voxels_updated", s.sculptVoxelsUpdated},
          {"sculpt_update_seconds", s.sculptUpdateSeconds},
          {"grid_sculpts", s.gridSculpts},
          {"exact_sculpts", s.exactSculpts},
          {"traces", s.traces},
          {"trace_cells", s.traceCells},
          {"exact_fallbacks", s.exactFallbacks},
          {"feature_fallbacks", s.featureFallbacks},
          {"hit_rate", s.hitRate()},
          {"bytes", s.bytes},
          {"fill_seconds", s.fillSeconds},
          {"prefill_leaves", s.prefillLeaves},
          {"prefill_seconds", s.prefillSeconds},
          {"max_error_voxels", s.maxErrorVoxels}};
}

nlohmann::json paintReportToJson(const PaintReport& report) {
  nlohmann::json strokes = nlohmann::json::array();
  std::size_t fallbackCount = 0, polishedCount = 0, splitCount = 0;
  double worstError = 0.0;
  std::size_t movedCount = 0;
  for (const StrokeReport& s : report.strokes) {
    nlohmann::json fallbacks = nlohmann::json::array();
    for (const DepthFallback& f : s.fallbacks)
      fallbacks.push_back({{"point", f.point}, {"kind", depthSourceName(f.source)}, {"residual", f.residual}});
    fallbackCount += s.fallbacks.size();
    polishedCount += s.polished ? 1 : 0;
    if (s.piece == 0) splitCount += s.splits;
    nlohmann::json j = {{"kind", s.kind},
                        {"index", s.index},
                        {"action", s.action},
                        {"piece", s.piece},
                        {"pieces", s.pieces},
                        {"splits", s.splits},
                        {"input_points", s.inputPoints},
                        {"points", s.points},
                        {"inserted_points", s.insertedPoints},
                        {"iterations", s.optimization.iterations},
                        {"evaluations", s.optimization.evaluations},
                        {"converged", s.optimization.converged},
                        {"solver_note", s.optimization.note},
                        {"initial_energy", termsJson(s.optimization.initial)},
                        {"energy", termsJson(s.optimization.final)},
                        {"no_hit", !s.anyHit},
                        {"fallbacks", fallbacks},
                        {"polished", s.polished},
                        {"time_ms", s.milliseconds}};
    j["max_error_voxels"] = s.maxErrorVoxels ? nlohmann::json(*s.maxErrorVoxels) : nlohmann::json(nullptr);
    if (s.maxErrorVoxels) worstError = std::max(worstError, *s.maxErrorVoxels);
    if (s.polish)
      j["polish"] = {{"iterations", s.polish->iterations},
                     {"energy", termsJson(s.polish->final)},
                     {"solver_note", s.polish->note},
                     {"exact_points", s.polishExactPoints}};
    if (s.kind == "sculpt" && s.piece == 0) {
      nlohmann::json moved = nlohmann::json::array();
      for (const CarriedStrokeMove& m : s.movedStrokes)
        moved.push_back({{"action", m.action},
                         {"max_move", m.moved.maxWorld},
                         {"median_move", m.moved.medianWorld},
                         {"resplit", m.moved.resplit}});
      movedCount += s.movedStrokes.size();
      j["reembedded_strokes"] = s.reembeddedStrokes;
      j["moved_strokes"] = std::move(moved);
      j["carry_ms"] = s.carryMilliseconds;
    }
    strokes.push_back(std::move(j));
  }
  nlohmann::json caches = nlohmann::json::array();
  for (const ProxyCacheReport& c : report.caches) {
    nlohmann::json j = {{"proxy", c.proxy}, {"voxel_size", c.voxelSize}, {"tolerance_voxels", c.toleranceVoxels}};
    j.update(fieldCacheStatsToJson(c.stats));
    caches.push_back(std::move(j));
  }
  return {{"format", "overcoat-paint-report"},
          {"version", 1},
          {"input", report.input},
          {"mode", report.mode},
          {"time_ms", report.milliseconds},
          {"summary",
           {{"entries", report.strokes.size()},
            {"fallbacks", fallbackCount},
            {"splits", splitCount},
            {"polished", polishedCount},
            {"moved_strokes", movedCount},
            {"max_error_voxels", report.mode == "cached" ? nlohmann::json(worstError) : nlohmann::json(nullptr)}}},
          {"strokes", strokes},
          {"caches", caches}};
}

}  // namespace overcoat
