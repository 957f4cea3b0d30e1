// A save killed with SIGKILL part-way never leaves a half file: the target is always the
// previous complete version or the new one.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "paint/atomic_file.h"
#include "run_command.h"
#include "script_files.h"

using namespace overcoat;

namespace {

// Large enough that writing it takes a while, so kills land mid-write.
std::string content(char fill) { return std::string(1, fill) + std::string(24 << 20, fill) + "\n"; }

}  // namespace

TEST_CASE("a writer killed with SIGKILL mid-save leaves the previous file intact", "[paint][atomic]") {
  const test::TempFolder folder("atomic-kill");
  const std::string path = folder.file("painting.json");
  const std::string oldContent = content('a'), newContent = content('b');
  writeFileAtomically(path, oldContent);

  int killedMidWrite = 0;
  for (int round = 0; round < 12; ++round) {
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      // The writer: saves the new content over and over until killed.
      try {
        for (;;) writeFileAtomically(path, newContent);
      } catch (...) {
        ::_exit(2);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5 + 13 * round));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    REQUIRE(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == SIGKILL);

    const std::string now = test::slurp(path);
    const bool intact = now == oldContent || now == newContent;
    CHECK(intact);
    // A temporary file left by the killed writer shows the kill landed during a write.
    const std::string temp = path + ".tmp." + std::to_string(child);
    if (std::filesystem::exists(temp)) {
      ++killedMidWrite;
      std::filesystem::remove(temp);
    }
    writeFileAtomically(path, oldContent);
  }
  INFO("kills that landed mid-write: " << killedMidWrite);
  CHECK(killedMidWrite > 0);  // the test did exercise a torn write
}
