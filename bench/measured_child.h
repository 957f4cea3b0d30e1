#pragma once
// Runs a program as a child process and measures it as a user would: wall seconds and its
// peak resident memory (wait4's ru_maxrss), with its standard output kept in a file.

#include <string>
#include <vector>

namespace overcoat::bench {

struct MeasuredChild {
  int exitCode = -1;        // the child's exit status; 128 + N when killed by signal N
  double seconds = 0.0;     // wall time from fork to reaped
  double peakRssBytes = 0;  // the child's own peak resident set, bytes
};

// Runs argv[0] (a path) with argv, stdout to stdoutPath, stderr inherited. Throws
// std::runtime_error when the child cannot be started.
MeasuredChild runMeasuredChild(const std::vector<std::string>& argv, const std::string& stdoutPath);

}  // namespace overcoat::bench
