#pragma once
// Which viewport gesture a mouse button starts, under the artist's chosen convention.
//   Blender: middle drag orbits, Shift+middle pans, Ctrl+middle zooms, the wheel zooms.
//   Maya:    Alt+left orbits, Alt+middle pans, Alt+right zooms, the wheel zooms.
// Left without Alt paints in both.

#include "app/input_event.h"

namespace overcoat::app {

enum class NavigationStyle { Blender, Maya };
enum class Gesture { None, Paint, Orbit, Pan, Zoom };

// "blender" / "maya".
const char* navigationStyleName(NavigationStyle style);

// The gesture a press of `button` with modifiers `mods` (kMod* bits) starts.
Gesture gestureFor(NavigationStyle style, MouseButton button, int mods);

}  // namespace overcoat::app
