#pragma once
// Small timing and machine-description helpers shared by the benchmarks.

#include <algorithm>
#include <chrono>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace overcoat::bench {

inline double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Median of several repetitions of `work` (seconds each), after one warm-up run.
template <typename Work>
double medianSeconds(int repetitions, Work&& work) {
  work();
  std::vector<double> times;
  for (int r = 0; r < repetitions; ++r) {
    const double t0 = nowSeconds();
    work();
    times.push_back(nowSeconds() - t0);
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

// "CPU model, N hardware threads" from /proc/cpuinfo.
inline std::string machineDescription() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

}  // namespace overcoat::bench
