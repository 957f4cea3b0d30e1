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
// `setup` (optional) runs in each child before its writes, and the delay counts from its
// end: work that needs threads of its own (TBB) belongs there, since a fork keeps only the
// forking thread. afterTempAppears: the delay counts from the moment the temporary file
// appears instead, for writers that spend most of a save before they open it (a PNG is
// encoded first).
inline int killDuringWrites(const std::string& path, const std::function<void()>& write,
                            const std::function<void()>& resetToOld,
                            const std::function<bool(const std::string&)>& complete, int rounds, int firstDelayMs,
                            int stepMs, const std::function<void()>& setup = {}, bool afterTempAppears = false) {
  int killedMidWrite = 0;
  for (int round = 0; round < rounds; ++round) {
    int ready[2];
    REQUIRE(::pipe(ready) == 0);
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      ::close(ready[0]);
      try {
        if (setup) setup();
        const char byte = 1;
        if (::write(ready[1], &byte, 1) != 1) ::_exit(3);
        for (;;) write();
      } catch (...) {
        ::_exit(2);
      }
    }
    ::close(ready[1]);
    char byte = 0;
    const bool started = ::read(ready[0], &byte, 1) == 1;  // the child's setup is done
    ::close(ready[0]);
    if (!started) {
      int status = 0;
      ::waitpid(child, &status, 0);
      FAIL("the writer's setup failed (exit status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1) << ")");
    }
    const std::string temp = path + ".tmp." + std::to_string(child);
    const auto tempExists = [&] {
      return std::filesystem::exists(temp) || std::filesystem::exists(temp + std::filesystem::path(path).extension().string());
    };
    if (afterTempAppears) {
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (!tempExists() && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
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
