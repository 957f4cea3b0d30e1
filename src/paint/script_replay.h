#pragma once
// Replays an input script: loads its proxies, embeds every action in order on the exact
// field or the cache, applies sculpts, and returns the painting and the report.

#include "cache/field_cache.h"
#include "embed/stroke_embedder.h"
#include "paint/paint_report.h"
#include "paint/painting.h"

namespace overcoat {

enum class FieldMode { Exact, Cached };

struct ReplayOptions {
  FieldMode mode = FieldMode::Exact;
  StrokeEmbedderOptions embedder;   // lengthScaleWorld <= 0: each proxy mesh's largest half extent
  FieldCacheOptions cache;
  int polishIterations = 30;        // cached mode: exact-field iterations for a stroke over tolerance
};

struct ReplayResult {
  Painting painting;
  PaintReport report;
};

// Replays `script` (as loaded by loadInputScript). Throws FormatError naming the script
// and the JSON path when a proxy mesh cannot be loaded (the mesh loader's message
// included), or an action cannot be embedded. Deterministic: the same script and options
// give the same painting.
ReplayResult replayInputScript(const InputScript& script, const ReplayOptions& options = {});

}  // namespace overcoat
