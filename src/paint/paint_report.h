#pragma once
// What replaying an input script did, stroke by stroke (REPORT.json of `overcoat paint`):
// iterations, energies, fallbacks, splits, and on the cache the cross-check errors and
// polishes (issue 4).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cache/field_cache.h"
#include "embed/embedded_stroke.h"
#include "paint/stroke_displacement.h"

namespace overcoat {

// A stroke that a sculpt moved, and how far.
struct CarriedStrokeMove {
  std::size_t action = 0;
  StrokeDisplacement moved;
};

struct StrokeReport {
  std::string kind = "stroke";      // "stroke" (index into Painting::strokes) or "sculpt" (into sculpts)
  std::size_t index = 0;
  std::size_t action = 0;           // input action
  std::size_t piece = 0, pieces = 1;
  std::size_t splits = 0;           // contours the action's stroke was split at
  std::size_t inputPoints = 0;      // of the whole action
  std::size_t points = 0;           // of this piece, after refinement
  std::size_t insertedPoints = 0;
  bool anyHit = true;               // false: no ray of the action reached its level
  std::vector<DepthFallback> fallbacks;
  DepthOptimizerResult optimization;
  std::optional<double> maxErrorVoxels;  // cached mode: largest |cached - exact| at the final points
  bool polished = false;
  std::optional<DepthOptimizerResult> polish;
  std::size_t polishExactPoints = 0;  // points the polish put on the exact field (all: polished whole)
  double milliseconds = 0.0;        // wall time of the whole action: embedding, cross-check and
                                    // polish; in a replay, a sculpt's field update and carry too
  // A sculpt (its first piece): how many earlier strokes it reached and embedded again,
  // those that moved, and the time their re-embedding took (milliseconds).
  std::size_t reembeddedStrokes = 0;
  std::vector<CarriedStrokeMove> movedStrokes;
  double carryMilliseconds = 0.0;
};

struct ProxyCacheReport {
  std::string proxy;
  double voxelSize = 0.0;
  double toleranceVoxels = 0.0;
  FieldCacheStats stats;
};

struct PaintReport {
  std::string input;                // the script file
  std::string mode = "exact";       // "exact" or "cached"
  std::vector<StrokeReport> strokes;
  std::vector<ProxyCacheReport> caches;  // cached mode only
  double milliseconds = 0.0;        // whole replay
};

nlohmann::json paintReportToJson(const PaintReport& report);

// A cache's statistics under the keys the report's "caches" entries use.
nlohmann::json fieldCacheStatsToJson(const FieldCacheStats& stats);

}  // namespace overcoat
