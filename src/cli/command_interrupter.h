#pragma once
// The commands' Interrupter: a progress bar on a terminal stderr (util/progress_bar.h) and
// Ctrl+C. While one lives, SIGINT only asks the work to stop at its next step; the work
// then throws InterruptedError, the command writes nothing more, and main() exits with 130
// (128 + SIGINT), the shell's code for a command ended by Ctrl+C. Outputs are written
// durably (util/durable_file.h), so what was there before stays whole.

#include <signal.h>

#include <memory>
#include <string>

#include "util/interrupter.h"
#include "util/progress_bar.h"

namespace overcoat::cli {

class CommandInterrupter : public Interrupter {
 public:
  explicit CommandInterrupter(bool quiet);
  ~CommandInterrupter() override;  // the previous SIGINT action again
  CommandInterrupter(const CommandInterrupter&) = delete;
  CommandInterrupter& operator=(const CommandInterrupter&) = delete;

  void start(const char* name) override;
  bool wasInterrupted(int percent) override;
  void end() override;

 private:
  bool quiet_;
  std::unique_ptr<ProgressBar> bar_;
  std::size_t unknownSteps_ = 0;  // asks without a percent since start()
  struct sigaction previous_ {};
};

}  // namespace overcoat::cli
