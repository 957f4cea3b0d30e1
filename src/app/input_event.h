#pragma once
// One input event of the app: a pointer move, a button, a key, a wheel step, or a tool or
// brush change. Real GLFW callbacks and scripted events (event_script.h) are both turned
// into calls of the same App handlers, so a script drives exactly what a person would.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "geometry/camera.h"
#include "paint/paint_settings.h"

namespace overcoat::app {

enum class MouseButton { Left = 0, Middle = 1, Right = 2 };

// Modifier bits, equal to GLFW's GLFW_MOD_* so GLFW's mods pass through unchanged.
inline constexpr int kModShift = 0x1;
inline constexpr int kModCtrl = 0x2;
inline constexpr int kModAlt = 0x4;
inline constexpr int kModSuper = 0x8;

// A tool change as a script gives it: the tool and whichever of its settings were given.
struct ToolChange {
  PaintTool tool = PaintTool::LevelSet;
  std::optional<double> level;             // field units
  std::optional<double> endLevel;          // hair/feather: "levels": [start, end]
  std::optional<double> heightWorld;       // sculpt: along the outward gradient; < 0 inward
  std::optional<double> radiusWorld;       // sculpt: R
  std::optional<double> jitterAmount;      // field units; 0 disables
};

struct BrushChange {
  std::optional<std::array<double, 4>> color;  // straight RGBA 0..1
  std::optional<double> widthPixels;
  std::optional<std::string> shape;
  std::optional<std::string> tip;  // absolute path, or "" for the shape
};

struct InputEvent {
  enum class Type { Move, Down, Up, Key, Scroll, Tool, Brush, Wait };
  Type type = Type::Wait;
  std::string where;                 // "events[3]": names the event in messages
  Vec2 pWindow = Vec2::Zero();       // Move/Down/Up: window pixels, origin top-left, y down
  MouseButton button = MouseButton::Left;
  int key = 0;                       // Key: a GLFW key code
  int mods = 0;                      // kMod* bits held during the event
  double scrollSteps = 0.0;          // Scroll: wheel steps, positive away from the user (zoom in)
  ToolChange tool;
  BrushChange brush;
  int frames = 0;                    // Wait: frames to let pass
};

}  // namespace overcoat::app
