#include "render/brush_shape.h"

namespace overcoat {

const char* brushShapeName(BrushShape shape) {
  switch (shape) {
    case BrushShape::RoundHard: return "round_hard";
    case BrushShape::Flat: return "flat";
    case BrushShape::Bristle: return "bristle";
    case BrushShape::Square: return "square";
    default: return "round_soft";
  }
}

std::optional<BrushShape> parseBrushShape(const std::string& name) {
  if (name == "round_soft" || name == "soft") return BrushShape::RoundSoft;
  if (name == "round_hard" || name == "round" || name == "hard") return BrushShape::RoundHard;
  if (name == "flat") return BrushShape::Flat;
  if (name == "bristle") return BrushShape::Bristle;
  if (name == "square") return BrushShape::Square;
  return std::nullopt;
}

}  // namespace overcoat
