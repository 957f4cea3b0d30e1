#pragma once
// What the app's window-free tests share.

#include <string>

#include "app/message_log.h"

namespace overcoat::test {

// Whether any message in `log` holds `part`.
inline bool hasMessage(const app::MessageLog& log, const std::string& part) {
  for (const app::Message& m : log.messages())
    if (m.text.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace overcoat::test
