#pragma once
// Timing helpers shared by the benchmark cases: wall-clock seconds, and repeated
// measurements (warm-up, then several repetitions) summarised by median, min and max.

#include <algorithm>
#include <chrono>
#include <vector>

namespace overcoat::bench {

inline double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Median, fastest and slowest of the repetitions, in whatever unit they were scaled to.
struct RepeatStats {
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;
  int repetitions = 0;

  // The same statistics multiplied by `factor` (e.g. seconds to microseconds per query).
  RepeatStats scaled(double factor) const { return {median * factor, min * factor, max * factor, repetitions}; }
};

// Statistics of a list of samples (any unit); all zero for an empty list.
inline RepeatStats statsOf(std::vector<double> samples) {
  if (samples.empty()) return {};
  std::sort(samples.begin(), samples.end());
  return {samples[samples.size() / 2], samples.front(), samples.back(), static_cast<int>(samples.size())};
}

// Runs `work` `warmups` times untimed, then `repetitions` times timed; seconds per run.
template <typename Work>
RepeatStats repeatSeconds(int warmups, int repetitions, Work&& work) {
  for (int w = 0; w < warmups; ++w) work();
  std::vector<double> times;
  for (int r = 0; r < repetitions; ++r) {
    const double t0 = nowSeconds();
    work();
    times.push_back(nowSeconds() - t0);
  }
  return statsOf(std::move(times));
}

}  // namespace overcoat::bench
