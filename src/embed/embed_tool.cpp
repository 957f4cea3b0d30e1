#include "embed/embed_tool.h"

namespace overcoat {

const char* toolName(EmbedTool tool) {
  switch (tool) {
    case EmbedTool::LevelSet: return "level_set";
    case EmbedTool::Hair: return "hair";
    case EmbedTool::Feather: return "feather";
  }
  return "level_set";
}

std::optional<EmbedTool> parseTool(std::string_view name) {
  if (name == "level_set") return EmbedTool::LevelSet;
  if (name == "hair") return EmbedTool::Hair;
  if (name == "feather") return EmbedTool::Feather;
  return std::nullopt;
}

EnergyWeights toolWeights(EmbedTool tool) {
  if (tool == EmbedTool::LevelSet) return {1.0, 0.1, 0.0};
  return {1.0, 1.0, 0.05};
}

}  // namespace overcoat
