#pragma once
// The worker's Interrupter: the window's Cancel button asks the running job to stop, and
// the job's progress comes back for the bar beside it. Read and written across the UI and
// worker threads, so both are atomics; reset as each job starts.

#include <atomic>

#include "util/interrupter.h"

namespace overcoat::app {

class JobInterrupter : public Interrupter {
 public:
  void start(const char*) override { percent_.store(-1); }
  bool wasInterrupted(int percent) override {
    if (percent >= 0) percent_.store(percent);
    return cancelRequested_.load();
  }

  // From the UI thread.
  void requestCancel() { cancelRequested_.store(true); }
  bool cancelRequested() const { return cancelRequested_.load(); }
  // How far the job says it is, 0..100; -1 before it says, or when its size is not known.
  int percent() const { return percent_.load(); }
  // Before each job (BackgroundJob::start, under its lock).
  void reset() {
    cancelRequested_.store(false);
    percent_.store(-1);
  }

 private:
  std::atomic<bool> cancelRequested_{false};
  std::atomic<int> percent_{-1};
};

}  // namespace overcoat::app
