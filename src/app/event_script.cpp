#include "app/event_script.h"

#include <GLFW/glfw3.h>

#include <cctype>
#include <filesystem>
#include <map>

#include "paint/input_script.h"
#include "util/json_reader.h"
#include "util/error.h"

namespace overcoat::app {
namespace {

constexpr double kMaxCoordinatePixels = 1e6;  // beyond any window: a typo, not a position

int parseMods(const JsonReader& list) {
  int mods = 0;
  const std::size_t n = list.arraySize(0, 4);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string m = list.element(i).choice({"ctrl", "shift", "alt", "super"});
    if (m == "ctrl") mods |= kModCtrl;
    if (m == "shift") mods |= kModShift;
    if (m == "alt") mods |= kModAlt;
    if (m == "super") mods |= kModSuper;
  }
  return mods;
}

Vec2 parsePoint(const JsonReader& e) {
  return {e.member("x").numberIn(-kMaxCoordinatePixels, kMaxCoordinatePixels),
          e.member("y").numberIn(-kMaxCoordinatePixels, kMaxCoordinatePixels)};
}

MouseButton parseButton(const JsonReader& b) {
  const std::string name = b.choice({"left", "middle", "right"});
  if (name == "middle") return MouseButton::Middle;
  if (name == "right") return MouseButton::Right;
  return MouseButton::Left;
}

InputEvent parseEvent(const JsonReader& e, const std::string& folder) {
  InputEvent ev;
  ev.where = e.path();
  const std::string type = e.member("type").choice({"move", "down", "up", "key", "scroll", "tool", "brush", "wait"});
  if (type == "move") {
    e.allowOnly({"type", "x", "y", "mods"});
    ev.type = InputEvent::Type::Move;
    ev.pWindow = parsePoint(e);
  } else if (type == "down" || type == "up") {
    e.allowOnly({"type", "button", "x", "y", "mods"});
    ev.type = type == "down" ? InputEvent::Type::Down : InputEvent::Type::Up;
    ev.button = parseButton(e.member("button"));
    ev.pWindow = parsePoint(e);
  } else if (type == "key") {
    e.allowOnly({"type", "key", "mods"});
    ev.type = InputEvent::Type::Key;
    const JsonReader key = e.member("key");
    ev.key = keyCodeOfName(key.string());
    if (ev.key < 0) key.fail("unknown key '" + key.string() + "' (letters, digits, Home, End, Delete, Escape, Enter, Tab, Space, F1..F12)");
  } else if (type == "scroll") {
    e.allowOnly({"type", "x", "y", "steps", "mods"});
    ev.type = InputEvent::Type::Scroll;
    ev.pWindow = parsePoint(e);
    ev.scrollSteps = e.member("steps").numberIn(-100.0, 100.0);
  } else if (type == "tool") {
    e.allowOnly({"type", "name", "level", "levels", "height", "radius", "jitter"});
    ev.type = InputEvent::Type::Tool;
    const JsonReader name = e.member("name");
    if (!parsePaintTool(name.string(), ev.tool.tool))
      name.fail("unknown tool '" + name.string() + "' (level_set, hair, feather, sculpt, erase, pin)");
    if (auto l = e.optionalMember("level")) ev.tool.level = l->numberIn(-1e6, 1e6);
    if (auto ls = e.optionalMember("levels")) {
      const std::size_t n = ls->arraySize(1, 2);
      ev.tool.level = ls->element(0).numberIn(-1e6, 1e6);
      if (n == 2) ev.tool.endLevel = ls->element(1).numberIn(-1e6, 1e6);
    }
    if (auto h = e.optionalMember("height")) ev.tool.heightWorld = h->numberIn(-1e6, 1e6);
    if (auto r = e.optionalMember("radius")) {
      ev.tool.radiusWorld = r->number();
      if (!(*ev.tool.radiusWorld > 0.0)) r->fail("must be a positive number of world units");
    }
    if (auto j = e.optionalMember("jitter")) ev.tool.jitterAmount = j->numberIn(0.0, 1e6);
  } else if (type == "brush") {
    e.allowOnly({"type", "color", "width_px", "shape", "tip"});
    ev.type = InputEvent::Type::Brush;
    if (auto c = e.optionalMember("color")) {
      const std::vector<double> v = c->numbers(4);
      for (double x : v)
        if (x < 0.0 || x > 1.0) c->fail("colour components must be in [0, 1]");
      ev.brush.color = std::array<double, 4>{v[0], v[1], v[2], v[3]};
    }
    if (auto w = e.optionalMember("width_px")) {
      ev.brush.widthPixels = w->number();
      if (!(*ev.brush.widthPixels > 0.0 && *ev.brush.widthPixels <= 4096.0)) w->fail("must be in (0, 4096] pixels");
    }
    if (auto s = e.optionalMember("shape")) {
      const std::string shape = s->string();
      bool known = false;
      for (const char* b : brushShapes()) known = known || shape == b;
      if (!known) s->fail("unknown brush shape '" + shape + "'");
      ev.brush.shape = shape;
    }
    // A tip image, relative to the event file's folder; "" goes back to the shape.
    if (auto t = e.optionalMember("tip")) ev.brush.tip = t->string().empty() ? "" : resolveFileIn(folder, t->string());
  } else {
    e.allowOnly({"type", "frames"});
    ev.type = InputEvent::Type::Wait;
    ev.frames = static_cast<int>(e.member("frames").integer(0, 100000));
  }
  if (auto m = e.optionalMember("mods")) ev.mods = parseMods(*m);
  return ev;
}

}  // namespace

int keyCodeOfName(const std::string& name) {
  if (name.size() == 1) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
    if (c >= 'A' && c <= 'Z') return GLFW_KEY_A + (c - 'A');
    if (c >= '0' && c <= '9') return GLFW_KEY_0 + (c - '0');
  }
  if (name.size() >= 2 && name[0] == 'F') {
    const std::string digits = name.substr(1);
    if (digits.find_first_not_of("0123456789") == std::string::npos && digits.size() <= 2) {
      const int n = std::stoi(digits);
      if (n >= 1 && n <= 12) return GLFW_KEY_F1 + (n - 1);
    }
  }
  static const std::map<std::string, int> named = {
      {"Home", GLFW_KEY_HOME},     {"End", GLFW_KEY_END},       {"Delete", GLFW_KEY_DELETE},
      {"Escape", GLFW_KEY_ESCAPE}, {"Enter", GLFW_KEY_ENTER},   {"Tab", GLFW_KEY_TAB},
      {"Space", GLFW_KEY_SPACE},   {"Backspace", GLFW_KEY_BACKSPACE}};
  const auto it = named.find(name);
  return it == named.end() ? -1 : it->second;
}

std::vector<InputEvent> loadEventScript(const std::string& path) {
  const nlohmann::json json = readJsonFile(path);
  const JsonReader root(json, path, "");
  root.allowOnly({"events"});
  const JsonReader events = root.member("events");
  const std::size_t n = events.arraySize(0, 1000000);
  std::vector<InputEvent> out;
  out.reserve(n);
  const std::string folder = std::filesystem::path(path).parent_path().string();
  for (std::size_t i = 0; i < n; ++i) out.push_back(parseEvent(events.element(i), folder.empty() ? "." : folder));
  return out;
}

}  // namespace overcoat::app
