#pragma once
// Ctrl+C in Python for long calls that run with the GIL released (paint, reembed, load):
// between the work's steps the interrupter takes the GIL and lets Python run its signal
// handlers; a KeyboardInterrupt (or any exception a handler raises) stops the work, which
// throws InterruptedError, and the call raises that Python exception. Only the calling
// thread asks it, as the work's step loops do.

#include <pybind11/pybind11.h>

#include <memory>

#include "util/interrupter.h"

namespace overcoat::python {

class PythonInterrupter : public Interrupter {
 public:
  bool wasInterrupted(int) override {
    if (raised_) return true;
    pybind11::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) raised_ = std::make_unique<pybind11::error_already_set>();
    return raised_ != nullptr;
  }
  // Runs `work` (which passes this interrupter on); when it stopped because a handler raised,
  // raises that exception in Python instead of the InterruptedError. Call with the GIL held.
  template <typename Work>
  auto run(Work&& work) -> decltype(work()) {
    try {
      pybind11::gil_scoped_release release;
      return work();
    } catch (const InterruptedError&) {
      if (raised_) throw std::move(*raised_);
      throw;
    }
  }

 private:
  std::unique_ptr<pybind11::error_already_set> raised_;
};

}  // namespace overcoat::python
