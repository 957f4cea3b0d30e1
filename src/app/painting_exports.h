#pragma once
// The app's exports that need no GL: stroke centerlines as OBJ or curves JSON, and a
// proxy's sculpted canvas surface as an OpenVDB level set (as `overcoat export-field`).
// All are written atomically; all throw IoError naming the file when it cannot be written.

#include <string>

#include "paint/document_canvas.h"
#include "paint/painting.h"
#include "util/interrupter.h"

namespace overcoat::app {

void exportCurvesObj(const Painting& painting, const std::string& source, const std::string& path);
void exportCurvesJson(const Painting& painting, const std::string& source, const std::string& path);

// The zero level set of `proxy`'s field (sculpts included), filled through a fresh sparse
// cache with the export-field defaults. Reads the canvas only (safe on the worker thread).
// Throws ArgumentError when the proxy has no field, and InterruptedError, writing nothing,
// when `interrupter` (may be null) stops the fill.
void exportFieldVdb(const DocumentCanvas& canvas, const std::string& proxy, const std::string& path,
                    Interrupter* interrupter = nullptr);

}  // namespace overcoat::app
