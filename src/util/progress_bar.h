#pragma once
// A progress bar on stderr for work that takes more than about a second. Silent when
// stderr is not a terminal or when the user asked for --quiet; never shown for work that
// finishes within the first second. The delay can be changed with the environment variable
// OVERCOAT_PROGRESS_AFTER_MS (milliseconds; the tests set 0 to see the bar on short work).

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace overcoat {

class ProgressBar {
 public:
  // `label` names the work ("embedding", "rendering frames"); `total` counts its steps.
  ProgressBar(std::string label, std::size_t total, bool quiet)
      : label_(std::move(label)), total_(total), enabled_(!quiet && ::isatty(STDERR_FILENO)),
        delay_(delayFromEnvironment()), start_(std::chrono::steady_clock::now()) {}
  ~ProgressBar() { finish(); }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // Also shows an estimate of the time left, from the rate so far (off by default).
  ProgressBar& showTimeLeft(bool on = true) {
    showTimeLeft_ = on;
    return *this;
  }

  // Reports that `done` of the total steps are complete. Cheap to call often: redraws at
  // most ten times a second.
  void update(std::size_t done) {
    if (!dueToDraw()) return;
    const double fraction = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(stderr, "\r%s [%s%s] %zu/%zu", label_.c_str(), std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, ' ').c_str(), done, total_);
    if (showTimeLeft_ && done > 0 && done <= total_) {
      const double elapsedSeconds = std::chrono::duration<double>(lastDraw_ - start_).count();
      std::fprintf(stderr, ", %.0f s left ", elapsedSeconds * static_cast<double>(total_ - done) / static_cast<double>(done));
    }
    std::fflush(stderr);
  }

  // For work whose size is not known: `steps` done so far, as a count instead of a bar.
  void updateSteps(std::size_t steps) {
    if (!dueToDraw()) return;
    std::fprintf(stderr, "\r%s: %zu steps", label_.c_str(), steps);
    std::fflush(stderr);
  }

  // Clears the line (once); called by the destructor too.
  void finish() {
    if (drawn_) std::fprintf(stderr, "\r%s\r", std::string(label_.size() + kWidth + 50, ' ').c_str());
    drawn_ = false;
  }

 private:
  static constexpr int kWidth = 30;
  // Whether to draw now (shown, past the delay, a tenth of a second since the last draw);
  // if so, the draw is counted as made.
  bool dueToDraw() {
    if (!enabled_) return false;
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < delay_ || now - lastDraw_ < std::chrono::milliseconds(100)) return false;
    lastDraw_ = now;
    drawn_ = true;
    return true;
  }
  static std::chrono::milliseconds delayFromEnvironment() {
    const char* text = std::getenv("OVERCOAT_PROGRESS_AFTER_MS");
    char* end = nullptr;
    const long ms = text ? std::strtol(text, &end, 10) : 1000;
    return std::chrono::milliseconds(text && end != text && *end == '\0' && ms >= 0 ? ms : 1000);
  }
  std::string label_;
  std::size_t total_;
  bool enabled_;
  std::chrono::milliseconds delay_;
  bool drawn_ = false;
  bool showTimeLeft_ = false;
  std::chrono::steady_clock::time_point start_, lastDraw_{};
};

}  // namespace overcoat
