#pragma once
// Runs a command line through /bin/sh and captures its exit code, stdout and stderr, for
// tests that drive the CLI as a user would.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace overcoat::test {

struct CommandResult {
  int exitCode = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `commandLine` is passed to the shell as is: quote arguments yourself.
inline CommandResult runCommand(const std::string& commandLine) {
  static int counter = 0;  // unique capture files within this process
  const std::string base = (std::filesystem::temp_directory_path() /
                            ("overcoat_cmd_" + std::to_string(::getpid()) + "_" + std::to_string(counter++)))
                               .string();
  const std::string full = commandLine + " >" + base + ".out 2>" + base + ".err";
  const int status = std::system(full.c_str());
  CommandResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  std::filesystem::remove(base + ".out");
  std::filesystem::remove(base + ".err");
  return r;
}

inline std::string cli() { return OVERCOAT_CLI; }

}  // namespace overcoat::test
