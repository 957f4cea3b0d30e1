#include "app/message_log.h"

#include <cstdio>

namespace overcoat::app {

void MessageLog::post(MessageLevel level, std::string text, double timeSeconds) {
  const char* tag = level == MessageLevel::Error ? "error" : level == MessageLevel::Warning ? "warning" : "info";
  std::fprintf(stderr, "overcoat-app: %s: %s\n", tag, text.c_str());
  if (level == MessageLevel::Error) ++errors_;
  constexpr std::size_t kKept = 200;  // the panel shows the recent ones; stderr has them all
  if (messages_.size() >= kKept) messages_.erase(messages_.begin());
  messages_.push_back({level, std::move(text), timeSeconds});
}

}  // namespace overcoat::app
