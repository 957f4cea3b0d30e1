#pragma once
// The --play events (event_script.h) handed out one per frame, as a hand would give them:
// ImGui sees each pointer position for a frame, and a wait event holds the ones after it
// for its frames. GL-free; the App dispatches what it hands out.

#include <cstddef>
#include <vector>

#include "app/input_event.h"

namespace overcoat::app {

class ScriptPlayer {
 public:
  explicit ScriptPlayer(std::vector<InputEvent> events) : events_(std::move(events)) {}

  // This frame's event, or nullptr (a wait is running, or every event has been played). A
  // wait event is not handed out: it takes its own frame and then `frames` more.
  const InputEvent* next();
  // Every event played and no wait running.
  bool finished() const { return next_ >= events_.size() && waitFrames_ == 0; }

 private:
  std::vector<InputEvent> events_;
  std::size_t next_ = 0;
  int waitFrames_ = 0;
};

}  // namespace overcoat::app
