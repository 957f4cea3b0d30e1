#pragma once
// Stroke centerlines for other tools: OBJ polylines (Blender, Maya, Houdini import `l`
// elements as edges) and the "overcoat-curves" JSON of points, widths and colours per
// stroke for pipeline scripts (docs/file-format.md).

#include <nlohmann/json.hpp>
#include <string>

#include "paint/painting.h"

namespace overcoat {

// One object per stroke piece ("o stroke_<seq>"), its points as `v` lines (world units, 17
// significant digits) and one `l` element through them. A one-point stroke (a dab) is a
// lone `p` point element.
std::string strokesToObj(const Painting& painting, const std::string& source);

// {"format": "overcoat-curves", "version": 1, "source": ..., "curves": [{"seq", "proxy",
// "tool", "brush", "color", "points", "widths", "pressure"}, ...]}.
nlohmann::json strokesToCurvesJson(const Painting& painting, const std::string& source);

}  // namespace overcoat
