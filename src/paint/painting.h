#pragma once
// A painting (format "overcoat-painting", version 3; paper 3.2, DESIGN.md §5): its input
// (so it can be replayed), the proxies and cameras, the sculpt strokes, the embedded paint
// strokes in paint order, the brush presets and the current tool settings. Paths inside a
// painting are relative to its own folder. Version 3 strokes may be pinned, and its sculpts
// carry the strokes painted before them (paint/sculpt_carry.h). Version 2 files (embedded
// without the carry) load with their strokes as stored; version 1 files (no brushes, no
// settings) with default settings. Both are saved as version 3.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "paint/input_script.h"
#include "paint/paint_settings.h"
#include "util/document_writer.h"
#include "util/interrupter.h"
#include "util/durable_file.h"

namespace overcoat {

struct PaintingSculpt {
  std::size_t action = 0;           // index of the input action
  std::string proxy;
  std::vector<Vec3> pointsWorld;    // centerline, world units
  double radius = 0.0;              // R, world units
  double amplitude = 0.0;           // K, field units
  double height = 0.0;              // the height asked for, world units
  double level = 0.0;               // the level the centerline was embedded on
};

struct PaintingStroke {
  std::size_t action = 0;           // index of the input action (a split stroke repeats it)
  std::size_t seq = 0;              // paint order, from 1; later strokes cover earlier ones
  std::size_t piece = 0;            // which piece of a stroke split at contours, from 0
  std::size_t pieces = 1;
  std::string proxy;
  std::string camera;
  ToolSettings tool;
  Brush brush;
  std::vector<Vec3> pointsWorld;    // centerline, world units
  std::vector<Vec3> rays;           // unit view direction of each point's ray
  std::vector<double> widthWorld;   // world units, per point
  std::vector<double> pressure;     // 0..1, per point
  std::vector<Vec2> sPixels;        // where each point was painted (pixels in camera)
};

// The painting format version this build writes, and the oldest it reads.
inline constexpr int kPaintingVersion = 3;
inline constexpr int kOldestPaintingVersion = 1;

struct Painting {
  InputScript input;
  std::string embedding = "exact";  // "exact" or "cached": the field the strokes were embedded on
  std::vector<PaintingSculpt> sculpts;
  std::vector<PaintingStroke> strokes;
  std::vector<NamedBrush> brushes;  // presets, in the order the artist made them
  PaintSettings settings;           // what paints next
  int loadedVersion = kPaintingVersion;  // not saved: the version the file was written in
};

// The painting as JSON; proxy files are written relative to paintingFolder.
nlohmann::json paintingToJson(const Painting& painting, const std::string& paintingFolder);

// Writes the painting into `file` (proxy and tip files relative to `folder`) without
// building its document whole: the format, version, settings and the input's proxies and
// cameras first, then the actions, sculpts and strokes one by one (one line each in JSON
// text). The same document as paintingToJson, as JSON text or CBOR (util/document_writer.h).
void writePainting(const Painting& painting, const std::string& folder, DurableFile& file, DocumentEncoding encoding);

// Saves atomically (temp file, then rename; writePainting), as CBOR when the path ends in
// ".cbor", else as JSON text. Throws IoError.
void savePainting(const Painting& painting, const std::string& path);

// Reads and validates a painting, as strictly as an input script: FormatError naming the
// file, the JSON path and the problem (a wrong format or version, unknown or missing keys,
// wrong types, non-finite numbers, per-point arrays of different lengths, unknown names).
// A version newer than this build's, or older than the oldest it reads, is refused with
// the reason. Proxy files are resolved against the painting's folder but need not exist:
// a missing one is marked (ScriptProxy::missing) and its strokes are kept.
// loadPainting reads JSON text or CBOR, whatever the file's name, a chunk at a time and takes its actions, sculpts and strokes
// one by one (util/streamed_json.h), so neither its text nor its whole JSON tree is held.
// `interrupter` (may be null) hears the share of the file read and may stop the reading
// (InterruptedError).
Painting loadPainting(const std::string& path, Interrupter* interrupter = nullptr);
Painting parsePainting(const nlohmann::json& json, const std::string& file, const std::string& folder);

}  // namespace overcoat
