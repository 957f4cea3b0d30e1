#pragma once
// Messages for the person at the window: every error (a bad mesh, a bad file, a stroke that
// missed the canvas) is shown in the UI and echoed to stderr, so scripted runs and logs
// see the same text.

#include <string>
#include <vector>

namespace overcoat::app {

enum class MessageLevel { Info, Warning, Error };

struct Message {
  MessageLevel level = MessageLevel::Info;
  std::string text;
  double timeSeconds = 0.0;  // when it was posted (glfwGetTime)
};

class MessageLog {
 public:
  // Adds a message and writes "overcoat-app: error: text" to stderr.
  void post(MessageLevel level, std::string text, double timeSeconds);
  const std::vector<Message>& messages() const { return messages_; }
  std::size_t errorCount() const { return errors_; }
  void clear() { messages_.clear(); }

 private:
  std::vector<Message> messages_;
  std::size_t errors_ = 0;
};

}  // namespace overcoat::app
