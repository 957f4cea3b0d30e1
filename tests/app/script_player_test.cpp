// The script player hands out one event a frame; a wait holds the rest for its frames.

#include <catch2/catch.hpp>

#include "app/script_player.h"

using namespace overcoat::app;

TEST_CASE("The script player gives one event a frame and waits take their frames", "[app][script]") {
  InputEvent move;
  move.type = InputEvent::Type::Move;
  InputEvent wait;
  wait.type = InputEvent::Type::Wait;
  wait.frames = 2;
  InputEvent down;
  down.type = InputEvent::Type::Down;
  ScriptPlayer player({move, wait, down});
  std::vector<int> perFrame;  // the type handed out each frame, -1 for none
  while (!player.finished()) {
    const InputEvent* e = player.next();
    perFrame.push_back(e ? static_cast<int>(e->type) : -1);
  }
  // move; the wait's own frame and its two; down.
  CHECK(perFrame == std::vector<int>{int(InputEvent::Type::Move), -1, -1, -1, int(InputEvent::Type::Down)});
  CHECK(player.next() == nullptr);
  CHECK(ScriptPlayer({}).finished());
}
