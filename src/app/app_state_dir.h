#pragma once
// Where the app keeps what outlives a session: recent files and recovery (autosave) files.
// $OVERCOAT_APP_STATE_DIR if set (tests point it at a temporary folder), else
// $XDG_STATE_HOME/overcoat-app, else ~/.local/state/overcoat-app.

#include <string>

namespace overcoat::app {

// The folder, created if missing. Throws IoError when it cannot be created.
std::string appStateDir();

}  // namespace overcoat::app
