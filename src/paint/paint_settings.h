#pragma once
// What the artist has chosen to paint with next (paper 3.3.3, 3.4): the tool, its levels
// and jitter, the sculpt radius and height, the brush, and the named brush presets. Saved
// with the painting (since version 2) so a reopened painting continues with the same tools.

#include <string>
#include <vector>

#include "embed/embed_tool.h"
#include "paint/brush.h"

namespace overcoat {

// The active tool: one of the embedding tools, sculpting, or erasing/selecting strokes.
enum class PaintTool { LevelSet, Hair, Feather, Sculpt, Erase, Pin };

// Erase and Pin pick existing strokes by a screen path; they embed nothing.
inline bool picksStrokes(PaintTool tool) { return tool == PaintTool::Erase || tool == PaintTool::Pin; }

// "level_set", "hair", "feather", "sculpt", "erase", "pin".
const char* paintToolName(PaintTool tool);
// The tool of that name; false when there is none.
bool parsePaintTool(const std::string& name, PaintTool& tool);

struct NamedBrush {
  std::string name;
  Brush brush;

  bool operator==(const NamedBrush&) const = default;
};

// C of eq. 10 unless a painting sets its own: world units of depth a stroke's splats come
// forward per sequence number. A constant, so adding a stroke moves no other stroke's
// splats in the order (the old default, a share of the painting's size over its stroke
// count, reordered the whole painting at each stroke). With 5e-5 the 3,000th stroke comes
// forward by 0.15 world units; a painting at another scale sets its own ("depth_offset").
inline constexpr double kDefaultDepthOffsetWorld = 5e-5;

// Which way eq. 10 shifts a splat's centre, by C per sequence number, before the splats are
// sorted by view depth (docs/rendering.md; bench render.popping measures both).
enum class SplatOrder {
  PaintingRay,  // q = p - C seq d along the ray the point was painted along: the paper's eq. 10
  ViewAxis,     // q = p - C seq f along the view's axis: the same depth shift from every view
};
// "painting_ray", "view_axis".
const char* splatOrderName(SplatOrder order);
// The order of that name; false when there is none.
bool parseSplatOrder(const std::string& name, SplatOrder& order);
inline constexpr SplatOrder kDefaultSplatOrder = SplatOrder::PaintingRay;

struct PaintSettings {
  PaintTool tool = PaintTool::LevelSet;
  double level = 0.0;               // level set tool; hair/feather start level (field units)
  double endLevel = 0.1;            // hair/feather end level (field units)
  LevelJitter jitter;               // amount 0: off
  double sculptHeightWorld = 0.05;  // along the outward gradient; negative sculpts inward
  double sculptRadiusWorld = 0.2;   // R, world units
  Brush brush;
  bool pressureFromSpeed = false;   // without a tablet: pressure from drawing speed, else 1
  double depthOffsetWorld = kDefaultDepthOffsetWorld;  // C of eq. 10 for this painting (>= 0)
  SplatOrder splatOrder = kDefaultSplatOrder;          // how C shifts the splats

  // The embedding settings of the tool (Sculpt and Erase embed on `level`).
  ToolSettings toolSettings() const;

  bool operator==(const PaintSettings& o) const;
};

}  // namespace overcoat
