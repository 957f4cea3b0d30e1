#pragma once
// One figure of a benchmark case, as the runner prints it and writes it to JSON, and the
// options every case receives.

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_timer.h"

namespace overcoat::bench {

struct BenchResult {
  std::string name;  // the case name ("field.exact_query"), or case name + "." + detail
  double value = 0.0;
  std::string unit;
  std::string peer;  // what value is compared against; "" for none
  double peerValue = std::numeric_limits<double>::quiet_NaN();  // same unit as value
  int threads = 1;   // threads the measured code used
  bool timed = false;  // value is stats.median of repeated timings
  RepeatStats stats;   // in `unit`, when timed
  nlohmann::json extra = nlohmann::json::object();  // further figures of this result

  bool hasPeer() const { return !peer.empty() && std::isfinite(peerValue); }
  // value / peerValue (NaN without a peer): below 1 means less time, bytes or angle than the peer.
  double ratio() const { return hasPeer() && peerValue != 0.0 ? value / peerValue : std::numeric_limits<double>::quiet_NaN(); }
};

using BenchResults = std::vector<BenchResult>;

// What the runner's command line sets for every case.
struct BenchOptions {
  bool quick = false;              // the smoke-test sizes: fewer points, strokes, repetitions
  std::string glBackend = "auto";  // render cases: auto, osmesa or egl
  double brushDiameterPixels = 8.0;  // render cases: mean brush diameter at paint time
};

// A timed result: value is the median of `stats` (already in `unit`).
inline BenchResult timedResult(std::string name, const RepeatStats& stats, std::string unit, int threads) {
  BenchResult r;
  r.name = std::move(name);
  r.value = stats.median;
  r.unit = std::move(unit);
  r.threads = threads;
  r.timed = true;
  r.stats = stats;
  return r;
}

// An untimed result (a count, a fraction, an angle, bytes).
inline BenchResult plainResult(std::string name, double value, std::string unit) {
  BenchResult r;
  r.name = std::move(name);
  r.value = value;
  r.unit = std::move(unit);
  return r;
}

}  // namespace overcoat::bench
