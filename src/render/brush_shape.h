#pragma once
// The brush tips a splat is stamped with (textures in brush_textures.h).

#include <cstdint>
#include <optional>
#include <string>

namespace overcoat {

enum class BrushShape { RoundSoft = 0, RoundHard = 1, Flat = 2, Bristle = 3, Square = 4 };
inline constexpr int kBrushShapeCount = 5;
// Brush tip images (brush_tip_image.h) follow the shapes in the texture array: tip k is layer
// kBrushShapeCount + k. The tile compositor keeps the layer in 5 bits.
inline constexpr int kMaxBrushTips = 32 - kBrushShapeCount;
// The seed of the bristle brush's streaks unless a caller picks another.
inline constexpr std::uint32_t kDefaultBrushSeed = 1;

// "round_soft", "round_hard", "flat", "bristle", "square".
const char* brushShapeName(BrushShape shape);
// Parses a shape name. Also accepts the input script's names (issue 4): "round" is
// round_hard, "soft" is round_soft, "square" is square. Empty for anything else.
std::optional<BrushShape> parseBrushShape(const std::string& name);

}  // namespace overcoat
