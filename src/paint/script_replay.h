#pragma once
// Replays an input script: loads its proxies, embeds every action in order on the exact
// field or the cache, applies sculpts, and returns the painting and the report.

#include <functional>

#include "paint/document_canvas.h"
#include "paint/paint_report.h"
#include "paint/painting.h"
#include "util/interrupter.h"

namespace overcoat {

using ReplayOptions = CanvasOptions;

struct ReplayResult {
  Painting painting;
  PaintReport report;
};

// Replays `script` (as loaded by loadInputScript). Throws FormatError naming the script
// and the JSON path when a proxy mesh cannot be loaded (the mesh loader's message
// included), or an action cannot be embedded. Deterministic: the same script and options
// give the same painting.
// `interrupter` (if given) hears of each action done and may stop the replay after any
// action: InterruptedError, nothing returned.
ReplayResult replayInputScript(const InputScript& script, const ReplayOptions& options = {},
                               Interrupter* interrupter = nullptr);

// Embeds every action of `state` again, in order, on a fresh canvas of its proxies (the
// re-embed of the painting issue: after a proxy was replaced or moved, or sculpts
// changed). Sculpt kernels are re-measured on the new canvas. Throws as replayInputScript,
// naming `file`.
std::vector<DocumentAction> reembedActions(const DocumentState& state, const std::string& file,
                                           const ReplayOptions& options = {}, Interrupter* interrupter = nullptr);

}  // namespace overcoat
