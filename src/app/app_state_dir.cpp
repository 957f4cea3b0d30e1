#include "app/app_state_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "util/error.h"

namespace overcoat::app {

std::string appStateDir() {
  namespace fs = std::filesystem;
  fs::path dir;
  if (const char* v = std::getenv("OVERCOAT_APP_STATE_DIR"); v && *v) {
    dir = v;
  } else if (const char* x = std::getenv("XDG_STATE_HOME"); x && *x) {
    dir = fs::path(x) / "overcoat-app";
  } else if (const char* h = std::getenv("HOME"); h && *h) {
    dir = fs::path(h) / ".local" / "state" / "overcoat-app";
  } else {
    dir = fs::temp_directory_path() / "overcoat-app";
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw IoError(dir.string(), "", "cannot create the app's state folder: " + ec.message());
  return dir.string();
}

}  // namespace overcoat::app
