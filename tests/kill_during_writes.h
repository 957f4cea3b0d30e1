#pragma once
// The durability check every output kind shares: a child process writes a file over and
// over until SIGKILL lands, at a later moment each round; the target must then be one of
// the complete versions, never a torn one (util/durable_file.h).

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

#include "run_command.h"

namespace overcoat::test {

// Rounds in which the kill landed while a temporary file existed (mid-write).
// `write` is the writer's one save; `resetToOld` puts the previous version back between
// rounds; `complete` says whether the target's bytes are one of the complete versions.
inline int killDuringWrites(const std::string& path, const std::function<void()>& write,
                            const std::function<void()>& resetToOld,
                            const std::function<bool(const std::string&)>& complete, int rounds, int firstDelayMs,
                            int stepMs) {
  int killedMidWrite = 0;
  for (int round = 0; round < rounds; ++round) {
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      try {
        for (;;) write();
      } catch (...) {
        ::_exit(2);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(firstDelayMs + stepMs * round));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    REQUIRE(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == SIGKILL);
    const std::string now = slurp(path);
    INFO("round " << round << ": " << now.size() << " bytes");
    CHECK(complete(now));
    // A temporary file left by the killed writer shows the kill landed during a write.
    const std::string temp = path + ".tmp." + std::to_string(child);
    for (const std::string& t : {temp, temp + std::filesystem::path(path).extension().string()})
      if (std::filesystem::exists(t)) {
        ++killedMidWrite;
        std::filesystem::remove(t);
      }
    resetToOld();
  }
  return killedMidWrite;
}

}  // namespace overcoat::test
