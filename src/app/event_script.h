#pragma once
// The scripted-run event file of `overcoat-app --play EVENTS.json` (docs/app.md):
// {"events": [...]}, each event one of
//   {"type":"move","x":..,"y":..}                      (window pixels, origin top-left)
//   {"type":"down"|"up","button":"left|middle|right","x":..,"y":..}
//   {"type":"key","key":"Z","mods":["ctrl","shift"]}
//   {"type":"scroll","x":..,"y":..,"steps":..}
//   {"type":"tool","name":"level_set|hair|feather|sculpt|erase","level":..,"levels":[..],
//    "height":..,"radius":..,"jitter":..}
//   {"type":"brush","color":[r,g,b,a],"width_px":..,"shape":"..","tip":"tip.png"}
//   {"type":"wait","frames":N}
// Pointer events also take an optional "mods" list (Shift+middle drag pans).

#include <string>
#include <vector>

#include "app/input_event.h"

namespace overcoat::app {

// Reads and validates an event file. Throws IoError when it cannot be read and FormatError
// naming the file, the JSON path (events[3].button) and the problem for anything else:
// malformed JSON, unknown types, keys, buttons or key names, missing or non-finite values.
std::vector<InputEvent> loadEventScript(const std::string& path);

// The GLFW key code of a key name as scripts write it ("Z", "7", "Home", "F5", "Delete");
// -1 for a name it does not know.
int keyCodeOfName(const std::string& name);

}  // namespace overcoat::app
