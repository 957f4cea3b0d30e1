#pragma once
// The non-destructive edit of `overcoat reembed` (and the Python module's Painting.reembed):
// replace or move a proxy, or drop its sculpts, then embed every stroke again from its
// stored 2D input, and measure how far each stroke moved.


#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "paint/document.h"
#include "paint/stroke_displacement.h"
#include "util/interrupter.h"

namespace overcoat::cli {

struct ProxyChange {
  std::string proxy;                   // empty: the painting's only proxy
  std::string file;                    // replace the proxy's mesh with this file; empty keeps it
  std::optional<Mat4> worldFromMesh;   // new world-from-mesh transform, column-major
  std::optional<Vec3> translateWorld;  // move by this after the transform, world units
  bool removeSculpts = false;          // drop every sculpt stroke on the proxy
  bool cached = false;                 // embed on the cache (else as the painting was embedded)
};

struct StrokeMove {
  std::size_t action = 0, piece = 0;  // piece 0 stands for the whole stroke when it split
                                      // into another number of pieces
  StrokeDisplacement moved;
};

struct ReembedOutcome {
  std::string proxy;              // the proxy changed
  std::vector<StrokeMove> moves;  // one per stroke piece of the old painting
};

// Applies `change` to `document` as one undoable command, re-embedding every action. Checks
// the change before any work: ArgumentError (naming the flag: --proxy, --transform) for no
// change, an unknown or missing proxy name or a bad transform; IoError for a file that
// cannot be opened. Re-embedding throws as reembedActions, naming `paintingFile`.
// `interrupter` (if given) hears of each action done and may stop the work: InterruptedError,
// and `document` is left as it was.
ReembedOutcome reembedPainting(Document& document, const ProxyChange& change, const std::string& paintingFile,
                               Interrupter* interrupter = nullptr);

// The outcome as `overcoat reembed --json` prints it; `output` is the painting written.
nlohmann::json reembedOutcomeJson(const ReembedOutcome& outcome, const std::string& output);

}  // namespace overcoat::cli
