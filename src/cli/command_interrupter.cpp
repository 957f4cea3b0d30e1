#include "cli/command_interrupter.h"

#include <csignal>

namespace overcoat::cli {
namespace {

// A signal handler can only reach static storage: the one flag it sets, read by
// wasInterrupted on the working thread.
volatile std::sig_atomic_t interruptRequested = 0;

extern "C" void onInterrupt(int) { interruptRequested = 1; }

}  // namespace

CommandInterrupter::CommandInterrupter(bool quiet) : quiet_(quiet) {
  interruptRequested = 0;
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  ::sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, &previous_);
}

CommandInterrupter::~CommandInterrupter() { ::sigaction(SIGINT, &previous_, nullptr); }

void CommandInterrupter::start(const char* name) {
  bar_ = std::make_unique<ProgressBar>(name, 100, quiet_);
  unknownSteps_ = 0;
  bar_->showTimeLeft();
}

bool CommandInterrupter::wasInterrupted(int percent) {
  if (bar_) {
    if (percent >= 0)
      bar_->update(static_cast<std::size_t>(percent));
    else
      bar_->updateSteps(++unknownSteps_);  // a band fill's waves
  }
  return interruptRequested != 0;
}

void CommandInterrupter::end() { bar_.reset(); }

}  // namespace overcoat::cli
