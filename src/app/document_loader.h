#pragma once
// Opens what the app's FILE argument or File > Open names: a painting
// ("overcoat-painting": loaded as is) or an input script ("overcoat-input": replayed into
// a new, unsaved document).

#include <string>

#include "paint/document.h"
#include "paint/document_canvas.h"

namespace overcoat::app {

struct LoadedDocument {
  Document document;
  bool fromInputScript = false;
};

// Throws IoError (unreadable) and FormatError (file, JSON path, problem) as the painting and
// script loaders do, and FormatError for JSON that is neither; a script whose proxy or
// action cannot be replayed throws as replayInputScript.
// `interrupter` (may be null) may stop the reading or the replay (InterruptedError).
LoadedDocument loadAnyDocument(const std::string& path, const CanvasOptions& options, Interrupter* interrupter = nullptr);

}  // namespace overcoat::app
