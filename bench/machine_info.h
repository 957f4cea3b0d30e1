#pragma once
// The machine a benchmark ran on, read from /proc: CPU model, hardware threads and the load
// average (this VM is shared, so the load at the start and end of a run is part of its figures).

#include <string>

namespace overcoat::bench {

// "model name" of the first CPU in /proc/cpuinfo, or "unknown CPU".
std::string cpuModel();

// Hardware threads (std::thread::hardware_concurrency), at least 1.
unsigned hardwareThreads();

// The 1, 5 and 15 minute load averages from /proc/loadavg ("2.61 2.20 2.31"), or "unknown".
std::string loadAverage();

// The 1-minute load average as a number, or -1 when /proc/loadavg cannot be read.
double loadAverage1Minute();

}  // namespace overcoat::bench
