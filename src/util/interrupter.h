#pragma once
// Long work's progress and cancellation in one interface, the shape of OpenVDB's
// util::NullInterrupter: the work calls start() once, wasInterrupted(percent) between its
// steps and end() once. This base never interrupts and shows nothing; the CLI's
// (cli/command_interrupter.h) draws the progress bar and answers Ctrl+C.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace overcoat {

class Interrupter {
 public:
  virtual ~Interrupter() = default;
  // `name` says what the work is ("painting", "rendering frames").
  virtual void start(const char* name) { (void)name; }
  // How far the work is, in percent (0..100; -1 when the work's size is not known), and
  // whether it should stop. The work stops
  // at its next step boundary and throws InterruptedError, keeping nothing half-made.
  virtual bool wasInterrupted(int percent) {
    (void)percent;
    return false;
  }
  virtual void end() {}
};

// What work throws when its Interrupter asked it to stop.
class InterruptedError : public std::runtime_error {
 public:
  explicit InterruptedError(const std::string& what) : std::runtime_error(what + " interrupted") {}
};

// The work's side, for one run: start() now, end() when it goes out of scope (thrown or
// not). `interrupter` may be null (nothing to report to, nothing stops it).
class InterruptScope {
 public:
  InterruptScope(Interrupter* interrupter, const char* name) : interrupter_(interrupter), name_(name) {
    if (interrupter_) interrupter_->start(name);
  }
  ~InterruptScope() {
    if (interrupter_) interrupter_->end();
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  // Between steps of work whose size is not known: throws InterruptedError if the
  // interrupter asks to stop (no percent: -1).
  void check() const {
    if (interrupter_ && interrupter_->wasInterrupted(-1)) throw InterruptedError(name_);
  }
  // After step `done` of `total`: throws InterruptedError if the interrupter asks to stop.
  void step(std::size_t done, std::size_t total) const {
    if (!interrupter_) return;
    const int percent = total ? static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total)) : 100;
    if (interrupter_->wasInterrupted(percent)) throw InterruptedError(name_);
  }

 private:
  Interrupter* interrupter_;
  std::string name_;
};

}  // namespace overcoat
