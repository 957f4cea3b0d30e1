#pragma once
// The embedding tools of paper 3.3.3 and their settings: which energy weights they use and
// which level(s) they aim for.

#include <optional>
#include <string_view>

#include "embed/level_jitter.h"

namespace overcoat {

enum class EmbedTool {
  LevelSet,  // every point on one level (w = 1, 0.1, 0)
  Hair,      // across levels, leaving the start level along the gradient (w = 1 at the ends, 1, 0.05)
  Feather,   // across levels, leaving the start level tangentially
};

// "level_set", "hair", "feather": the names used by input scripts and paintings.
const char* toolName(EmbedTool tool);
// The tool of that name, or nullopt.
std::optional<EmbedTool> parseTool(std::string_view name);

// Weights of eq. 4: E = level * E_level + angle * E_angle + length * E_length.
struct EnergyWeights {
  double level = 1.0;
  double angle = 0.1;
  double length = 0.0;
};

// The paper's weights for the tool (3.3.3): level set (1, 0.1, 0); hair and feather
// (1 at the end points only, 1, 0.05).
EnergyWeights toolWeights(EmbedTool tool);

struct ToolSettings {
  EmbedTool tool = EmbedTool::LevelSet;
  double level = 0.0;     // level set tool: the level; hair/feather: the start level (field units)
  double endLevel = 0.0;  // hair/feather: the level of the last point (field units)
  LevelJitter jitter;     // random level offset; amount 0 disables it

  bool crossesLevels() const { return tool != EmbedTool::LevelSet; }
};

}  // namespace overcoat
