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

#include "kill_during_writes.h"
#include "run_command.h"
#include "script_files.h"
#include "util/durable_file.h"

using namespace overcoat;

namespace {

// Large enough that writing it takes a while, so kills land mid-write.
std::string content(char fill) { return std::string(1, fill) + std::string(24 << 20, fill) + "\n"; }

}  // namespace

TEST_CASE("a writer killed with SIGKILL mid-save leaves the previous file intact", "[paint][atomic]") {
  const test::TempFolder folder("atomic-kill");
  const std::string path = folder.file("painting.json");
  const std::string oldContent = content('a'), newContent = content('b');
  writeFileDurably(path, oldContent);
  const int killedMidWrite = test::killDuringWrites(
      path, [&] { writeFileDurably(path, newContent); }, [&] { writeFileDurably(path, oldContent); },
      [&](const std::string& bytes) { return bytes == oldContent || bytes == newContent; }, 12, 5, 13);
  INFO("kills that landed mid-write: " << killedMidWrite);
  CHECK(killedMidWrite > 0);  // the test did exercise a torn write
}
