// Autosave rotation and crash recovery (issue 9's data safety; the app's RecoveryStore):
// the last three autosaves are kept, a session that died without cleaning up is offered
// with its newest autosave, and a clean exit leaves nothing to recover.

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "app/recovery_store.h"
#include "paint/painting.h"

using namespace overcoat;
using app::RecoveryStore;
namespace fs = std::filesystem;

namespace {

// A painting told apart by its embedding and its number of brush presets.
Painting numbered(std::size_t n) {
  Painting p;
  ScriptCamera camera;
  camera.name = "front";
  p.input.cameras.push_back(camera);
  for (std::size_t i = 0; i < n; ++i) p.brushes.push_back({"brush" + std::to_string(i), Brush{}});
  return p;
}

struct StateDir {
  fs::path path = fs::temp_directory_path() / ("overcoat-recovery-test-" + std::to_string(::getpid()));
  StateDir() { fs::remove_all(path); }
  ~StateDir() { fs::remove_all(path); }
};

}  // namespace

TEST_CASE("autosaves rotate: the newest three are kept", "[app][recovery]") {
  const StateDir dir;
  RecoveryStore store(dir.path.string());
  for (std::size_t n = 1; n <= 5; ++n) store.autosave(numbered(n), "/work/painting.json");
  const fs::path folder = store.folder();
  CHECK(loadPainting((folder / "autosave.json").string()).brushes.size() == 5);
  CHECK(loadPainting((folder / "autosave.1.json").string()).brushes.size() == 4);
  CHECK(loadPainting((folder / "autosave.2.json").string()).brushes.size() == 3);
  CHECK(!fs::exists(folder / "autosave.3.json"));
}

TEST_CASE("a crashed session's newest autosave is offered, and a clean exit leaves none", "[app][recovery]") {
  const StateDir dir;
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // The session that crashes: autosaves twice, then dies without its destructor running.
    try {
      auto* store = new app::RecoveryStore(dir.path.string());
      store->autosave(numbered(1), "/work/painting.json");
      store->autosave(numbered(2), "/work/painting.json");
    } catch (...) {
      ::_exit(2);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);

  {
    app::RecoveryStore next(dir.path.string());
    const std::vector<app::RecoveryCandidate> offers = next.crashedSessions();
    REQUIRE(offers.size() == 1);
    CHECK(offers[0].sourcePath == "/work/painting.json");
    CHECK(loadPainting(offers[0].autosavePath).brushes.size() == 2);
    app::RecoveryStore::discard(offers[0]);
    CHECK(next.crashedSessions().empty());
    next.autosave(numbered(3), "");
  }
  // This session ended cleanly: nothing for the one after it.
  app::RecoveryStore after(dir.path.string());
  CHECK(after.crashedSessions().empty());
}
