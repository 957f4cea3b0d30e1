#pragma once
// What `overcoat paint` replays: an input script, or the input stored in a painting.

#include <string>

#include "paint/input_script.h"

namespace overcoat::cli {

// The script in `path`: an input script (loadInputScript), or the input a painting was made
// from, whose proxy files must then exist as a script's must. Throws IoError / FormatError
// naming the file and the place.
InputScript loadScriptOrPaintingInput(const std::string& path);

}  // namespace overcoat::cli
