#include "app/navigation.h"

namespace overcoat::app {

const char* navigationStyleName(NavigationStyle style) {
  return style == NavigationStyle::Maya ? "maya" : "blender";
}

Gesture gestureFor(NavigationStyle style, MouseButton button, int mods) {
  const bool alt = (mods & kModAlt) != 0;
  if (style == NavigationStyle::Maya && alt) {
    if (button == MouseButton::Left) return Gesture::Orbit;
    if (button == MouseButton::Middle) return Gesture::Pan;
    return Gesture::Zoom;
  }
  if (button == MouseButton::Left) return Gesture::Paint;
  if (button == MouseButton::Middle) {
    if (mods & kModShift) return Gesture::Pan;
    if (mods & kModCtrl) return Gesture::Zoom;
    return Gesture::Orbit;
  }
  return Gesture::None;
}

}  // namespace overcoat::app
