#pragma once
// What the artist has chosen to paint with next (paper 3.3.3, 3.4): the tool, its levels
// and jitter, the sculpt radius and height, the brush, and the named brush presets. Saved
// with the painting (version 2) so a reopened painting continues with the same tools.

#include <string>
#include <vector>

#include "embed/embed_tool.h"
#include "paint/brush.h"

namespace overcoat {

// The active tool: one of the embedding tools, sculpting, or erasing/selecting strokes.
enum class PaintTool { LevelSet, Hair, Feather, Sculpt, Erase };

// "level_set", "hair", "feather", "sculpt", "erase".
const char* paintToolName(PaintTool tool);
// The tool of that name; false when there is none.
bool parsePaintTool(const std::string& name, PaintTool& tool);

struct NamedBrush {
  std::string name;
  Brush brush;

  bool operator==(const NamedBrush&) const = default;
};

struct PaintSettings {
  PaintTool tool = PaintTool::LevelSet;
  double level = 0.0;               // level set tool; hair/feather start level (field units)
  double endLevel = 0.1;            // hair/feather end level (field units)
  LevelJitter jitter;               // amount 0: off
  double sculptHeightWorld = 0.05;  // along the outward gradient; negative sculpts inward
  double sculptRadiusWorld = 0.2;   // R, world units
  Brush brush;
  bool pressureFromSpeed = false;   // without a tablet: pressure from drawing speed, else 1

  // The embedding settings of the tool (Sculpt and Erase embed on `level`).
  ToolSettings toolSettings() const;

  bool operator==(const PaintSettings& o) const;
};

}  // namespace overcoat
