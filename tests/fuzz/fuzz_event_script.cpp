// libFuzzer target: the app's scripted-run event file (app/event_script.h) from a file. A
// bad file must be a typed refusal; what loads must hold what the loader promises: finite
// pointer positions and settings, known buttons and key codes, a name for each event.

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "app/event_script.h"
#include "fuzz_scratch.h"
#include "util/error.h"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

bool finite(const std::optional<double>& v) { return !v || std::isfinite(*v); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using overcoat::app::InputEvent;
  static const overcoat::fuzz::Scratch scratch("events");
  const std::string path = scratch.write("events.json", data, size);
  if (path.empty()) return 0;
  std::vector<InputEvent> events;
  try {
    events = overcoat::app::loadEventScript(path);
  } catch (const overcoat::Error&) {
    return 0;  // a clear, typed refusal is a correct answer to a bad file
  }
  for (const InputEvent& e : events) {
    require(!e.where.empty());
    require(e.pWindow.allFinite() && std::isfinite(e.scrollSteps));
    require(e.frames >= 0);
    require(e.button == overcoat::app::MouseButton::Left || e.button == overcoat::app::MouseButton::Middle ||
            e.button == overcoat::app::MouseButton::Right);
    if (e.type == InputEvent::Type::Key) require(e.key >= 0);
    require(finite(e.tool.level) && finite(e.tool.endLevel) && finite(e.tool.heightWorld) && finite(e.tool.radiusWorld) &&
            finite(e.tool.jitterAmount) && finite(e.brush.widthPixels));
    if (e.brush.color)
      for (double c : *e.brush.color) require(std::isfinite(c));
  }
  return 0;
}
