#include "paint/paint_settings.h"

#include <array>

namespace overcoat {

namespace {
constexpr std::array<std::pair<PaintTool, const char*>, 6> kToolNames = {{{PaintTool::LevelSet, "level_set"},
                                                                          {PaintTool::Hair, "hair"},
                                                                          {PaintTool::Feather, "feather"},
                                                                          {PaintTool::Sculpt, "sculpt"},
                                                                          {PaintTool::Erase, "erase"},
                                                                          {PaintTool::Pin, "pin"}}};
}  // namespace

const char* paintToolName(PaintTool tool) {
  for (const auto& [t, name] : kToolNames)
    if (t == tool) return name;
  return "level_set";
}

bool parsePaintTool(const std::string& name, PaintTool& tool) {
  for (const auto& [t, n] : kToolNames)
    if (name == n) {
      tool = t;
      return true;
    }
  return false;
}

const char* splatOrderName(SplatOrder order) { return order == SplatOrder::ViewAxis ? "view_axis" : "painting_ray"; }

bool parseSplatOrder(const std::string& name, SplatOrder& order) {
  if (name != "painting_ray" && name != "view_axis") return false;
  order = name == "view_axis" ? SplatOrder::ViewAxis : SplatOrder::PaintingRay;
  return true;
}

ToolSettings PaintSettings::toolSettings() const {
  ToolSettings s;
  s.level = level;
  s.jitter = jitter;
  if (tool == PaintTool::Hair || tool == PaintTool::Feather) {
    s.tool = tool == PaintTool::Hair ? EmbedTool::Hair : EmbedTool::Feather;
    s.endLevel = endLevel;
  }
  return s;
}

bool PaintSettings::operator==(const PaintSettings& o) const {
  return tool == o.tool && level == o.level && endLevel == o.endLevel && jitter.amount == o.jitter.amount &&
         jitter.per == o.jitter.per && jitter.seed == o.jitter.seed && sculptHeightWorld == o.sculptHeightWorld &&
         sculptRadiusWorld == o.sculptRadiusWorld && brush == o.brush && pressureFromSpeed == o.pressureFromSpeed &&
         depthOffsetWorld == o.depthOffsetWorld && splatOrder == o.splatOrder;
}

}  // namespace overcoat
