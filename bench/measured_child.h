#pragma once
// Runs a program as a child process and measures it as a user would: wall seconds and its
// peak resident memory (ru_maxrss), with its standard output kept in a file.
//
// A process forked from the bench holds the bench's resident pages until it execs, and the
// kernel keeps that in the new program's ru_maxrss: measured, a child of a process holding
// 2 GB reported 2 GB for /bin/true (posix_spawn the same). So the program is started by a
// launcher, a fresh and small overcoat-bench process, and its peak is the launcher's child's.

#include <string>
#include <vector>

namespace overcoat::bench {

struct MeasuredChild {
  int exitCode = -1;        // the child's exit status; 128 + N when killed by signal N
  double seconds = 0.0;     // wall time from fork to reaped (the launcher's start included)
  double peakRssBytes = 0;  // the program's own peak resident set, bytes
};

// Runs argv[0] (a path) with argv, stdout to stdoutPath, stderr inherited. Throws
// std::runtime_error when the child cannot be started or measured.
MeasuredChild runMeasuredChild(const std::vector<std::string>& argv, const std::string& stdoutPath);

// `overcoat ARGS...` (the CLI built beside the bench) as runMeasuredChild runs it; throws
// std::runtime_error naming `what` when it exits non-zero.
MeasuredChild runMeasuredCli(const std::vector<std::string>& args, const std::string& stdoutPath, const std::string& what);

// The whole text of a file ("" when it cannot be read).
std::string readTextFile(const std::string& path);

// The first argument that makes an overcoat-bench process the launcher:
// `overcoat-bench --measured-child-launcher RESULT PROGRAM ARGS...` runs PROGRAM, writes
// "PEAK_KB EXIT_STATUS" to RESULT and exits with PROGRAM's status. main() hands such a
// process to runAsMeasuredLauncher before anything else.
inline constexpr const char* kMeasuredLauncherFlag = "--measured-child-launcher";
int runAsMeasuredLauncher(int argc, char** argv);

}  // namespace overcoat::bench
