#include "app/script_player.h"

namespace overcoat::app {

const InputEvent* ScriptPlayer::next() {
  if (waitFrames_ > 0) {
    --waitFrames_;
    return nullptr;
  }
  if (next_ >= events_.size()) return nullptr;
  const InputEvent& e = events_[next_++];
  if (e.type == InputEvent::Type::Wait) {
    waitFrames_ = e.frames;
    return nullptr;
  }
  return &e;
}

}  // namespace overcoat::app
