#include "render/render_scene.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "util/error.h"

namespace overcoat {

const RenderCamera* RenderScene::findCamera(const std::string& name) const {
  for (const RenderCamera& c : cameras)
    if (c.name == name) return &c;
  return nullptr;
}

Aabb RenderScene::contentBounds() const {
  Aabb b;
  for (const RenderStroke& s : strokes)
    for (const Vec3& p : s.pointsWorld) b.extend(p);
  for (const RenderSculpt& s : sculpts)
    for (const Vec3& p : s.pointsWorld) b.extend(p);
  return b;
}

namespace {

using nlohmann::json;

// Reads one document, throwing FormatError(file, path, problem) at the first fault.
class PaintingReader {
 public:
  explicit PaintingReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw FormatError(file_, path, problem);
  }

  static const char* typeName(const json& j) {
    switch (j.type()) {
      case json::value_t::null: return "null";
      case json::value_t::object: return "an object";
      case json::value_t::array: return "an array";
      case json::value_t::string: return "a string";
      case json::value_t::boolean: return "a boolean";
      case json::value_t::discarded: return "nothing";
      default: return "a number";
    }
  }

  const json* find(const json& object, const std::string& key) const {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }
  const json& require(const json& object, const std::string& path, const std::string& key) const {
    const json* j = find(object, key);
    if (!j) fail(path, "missing key \"" + key + "\"");
    return *j;
  }

  void expectObject(const json& j, const std::string& path) const {
    if (!j.is_object()) fail(path, std::string("expected an object, got ") + typeName(j));
  }
  const json& expectArray(const json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, std::string("expected an array, got ") + typeName(j));
    return j;
  }
  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, std::string("expected a number, got ") + typeName(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "is not a finite number");
    return v;
  }
  double numberIn(const json& j, const std::string& path, double lo, double hi) const {
    const double v = number(j, path);
    if (v < lo || v > hi) {
      std::ostringstream os;
      os << "must be in [" << lo << ", " << hi << "], got " << v;
      fail(path, os.str());
    }
    return v;
  }
  long integer(const json& j, const std::string& path) const {
    if (!j.is_number_integer() && !j.is_number_unsigned()) {
      if (j.is_number() && std::isfinite(j.get<double>()) && j.get<double>() == std::floor(j.get<double>()))
        return static_cast<long>(j.get<double>());
      fail(path, std::string("expected an integer, got ") + (j.is_number() ? "a fraction" : typeName(j)));
    }
    return j.get<long>();
  }
  std::string string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, std::string("expected a string, got ") + typeName(j));
    return j.get<std::string>();
  }
  Vec3 vec3(const json& j, const std::string& path) const {
    expectArray(j, path);
    if (j.size() != 3) fail(path, "expected 3 numbers [x, y, z], got " + std::to_string(j.size()) + " values");
    return {number(j[0], path + "[0]"), number(j[1], path + "[1]"), number(j[2], path + "[2]")};
  }
  Vec4 color(const json& j, const std::string& path) const {
    expectArray(j, path);
    if (j.size() != 3 && j.size() != 4)
      fail(path, "expected [r, g, b] or [r, g, b, a], got " + std::to_string(j.size()) + " values");
    Vec4 c(0, 0, 0, 1);
    for (std::size_t k = 0; k < j.size(); ++k)
      c[static_cast<int>(k)] = numberIn(j[k], path + "[" + std::to_string(k) + "]", 0.0, 1.0);
    return c;
  }
  std::vector<Vec3> points(const json& j, const std::string& path) const {
    expectArray(j, path);
    std::vector<Vec3> out;
    out.reserve(j.size());
    for (std::size_t i = 0; i < j.size(); ++i) out.push_back(vec3(j[i], path + "[" + std::to_string(i) + "]"));
    return out;
  }
  std::vector<double> numbers(const json& j, const std::string& path, double lo, double hi) const {
    expectArray(j, path);
    std::vector<double> out;
    out.reserve(j.size());
    for (std::size_t i = 0; i < j.size(); ++i) out.push_back(numberIn(j[i], path + "[" + std::to_string(i) + "]", lo, hi));
    return out;
  }
  void sameLength(std::size_t n, std::size_t got, const std::string& path, const char* what) const {
    if (got != n)
      fail(path, std::string("has ") + std::to_string(got) + " " + what + " but the stroke has " + std::to_string(n) +
                     " points");
  }

  RenderCamera camera(const json& j, const std::string& path) const {
    expectObject(j, path);
    RenderCamera c;
    c.name = string(require(j, path, "name"), path + ".name");
    c.eye = vec3(require(j, path, "eye"), path + ".eye");
    c.target = vec3(require(j, path, "target"), path + ".target");
    if (const json* up = find(j, "up")) c.up = vec3(*up, path + ".up");
    if (const json* p = find(j, "projection")) {
      const std::string name = string(*p, path + ".projection");
      if (name == "perspective") c.projection = RenderProjection::Perspective;
      else if (name == "orthographic") c.projection = RenderProjection::Orthographic;
      else fail(path + ".projection", "expected \"perspective\" or \"orthographic\", got \"" + name + "\"");
    }
    if (const json* f = find(j, "fov_y_deg")) c.fovYDeg = number(*f, path + ".fov_y_deg");
    if (const json* h = find(j, "ortho_height")) c.orthoHeight = number(*h, path + ".ortho_height");
    const auto side = [&](const char* key) {
      const long v = integer(require(j, path, key), path + "." + key);
      if (v < 1 || v > kMaxImageSidePixels)
        fail(path + "." + key, "must be 1 to " + std::to_string(kMaxImageSidePixels) + " pixels, got " + std::to_string(v));
      return static_cast<int>(v);
    };
    c.widthPixels = side("width");
    c.heightPixels = side("height");
    try {
      c.validate(path);
    } catch (const ArgumentError& e) {
      fail(path, e.problem());
    }
    return c;
  }

  RenderStroke stroke(const json& j, const std::string& path) const {
    expectObject(j, path);
    RenderStroke s;
    const long seq = integer(require(j, path, "seq"), path + ".seq");
    if (seq < 0 || seq > 1'000'000'000) fail(path + ".seq", "must be 0 to 1e9, got " + std::to_string(seq));
    s.seq = static_cast<int>(seq);
    s.pointsWorld = points(require(j, path, "points"), path + ".points");
    const std::size_t n = s.pointsWorld.size();
    if (n == 0) fail(path + ".points", "a stroke needs at least one point");
    s.raysWorld = points(require(j, path, "rays"), path + ".rays");
    sameLength(n, s.raysWorld.size(), path + ".rays", "rays");
    for (std::size_t i = 0; i < n; ++i) {
      const double len = s.raysWorld[i].norm();
      if (!(len > 1e-12)) fail(path + ".rays[" + std::to_string(i) + "]", "is the zero vector (a ray needs a direction)");
      s.raysWorld[i] /= len;
    }
    s.widthWorld = numbers(require(j, path, "width"), path + ".width", 0.0, 1e30);
    sameLength(n, s.widthWorld.size(), path + ".width", "widths");
    s.pressure = numbers(require(j, path, "pressure"), path + ".pressure", 0.0, 1e6);
    sameLength(n, s.pressure.size(), path + ".pressure", "pressures");
    s.color = color(require(j, path, "color"), path + ".color");
    if (const json* colors = find(j, "colors")) {
      expectArray(*colors, path + ".colors");
      sameLength(n, colors->size(), path + ".colors", "colours");
      for (std::size_t i = 0; i < n; ++i) s.pointColors.push_back(color((*colors)[i], path + ".colors[" + std::to_string(i) + "]"));
    }
    // The paint module writes opacity equal to color[3] (brush.h: "a is the opacity"), so
    // opacity, when present, replaces the colour's alpha rather than multiplying it.
    if (const json* o = find(j, "opacity")) {
      s.opacity = numberIn(*o, path + ".opacity", 0.0, 1.0);
      s.color[3] = 1.0;
      for (Vec4& c : s.pointColors) c[3] = 1.0;
    }
    if (const json* b = find(j, "brush")) {
      const std::string bp = path + ".brush";
      expectObject(*b, bp);
      if (const json* shape = find(*b, "shape")) {
        const std::string name = string(*shape, bp + ".shape");
        const auto parsed = parseBrushShape(name);
        if (!parsed) fail(bp + ".shape", "unknown brush shape \"" + name + "\" (round, soft, square, round_soft, round_hard, flat, bristle)");
        s.brush.shape = *parsed;
      }
      if (const json* w = find(*b, "width_px")) numberIn(*w, bp + ".width_px", 0.0, 1e6);
      if (const json* pw = find(*b, "pressure_width")) s.brush.pressureToWidth = numberIn(*pw, bp + ".pressure_width", 0.0, 1.0);
      if (const json* po = find(*b, "pressure_opacity"))
        s.brush.pressureToOpacity = numberIn(*po, bp + ".pressure_opacity", 0.0, 1.0);
      if (const json* sp = find(*b, "spacing")) s.brush.spacing = numberIn(*sp, bp + ".spacing", 0.02, 2.0);
    }
    return s;
  }

  RenderProxy proxy(const json& j, const std::string& path, const std::filesystem::path& folder) const {
    expectObject(j, path);
    RenderProxy p;
    p.name = string(require(j, path, "name"), path + ".name");
    p.file = string(require(j, path, "file"), path + ".file");
    if (p.file.empty()) fail(path + ".file", "is empty");
    const std::filesystem::path f(p.file);
    p.resolvedPath = (f.is_absolute() ? f : folder / f).lexically_normal().string();
    if (const json* t = find(j, "transform")) {
      const std::vector<double> m = numbers(*t, path + ".transform", -1e30, 1e30);
      if (m.size() != 16) fail(path + ".transform", "expected 16 numbers (column-major 4x4), got " + std::to_string(m.size()));
      for (int k = 0; k < 16; ++k) p.worldFromMesh(k % 4, k / 4) = m[k];
      if (std::abs(p.worldFromMesh.determinant()) < 1e-30) fail(path + ".transform", "is singular");
    }
    return p;
  }

  RenderSculpt sculpt(const json& j, const std::string& path, const json& document,
                      const std::vector<RenderProxy>& proxies) const {
    expectObject(j, path);
    RenderSculpt s;
    s.pointsWorld = points(require(j, path, "points"), path + ".points");
    if (s.pointsWorld.empty()) fail(path + ".points", "a sculpt stroke needs at least one point");
    s.radius = number(require(j, path, "radius"), path + ".radius");
    if (!(s.radius > 0.0)) fail(path + ".radius", "must be a positive number of world units");
    s.amplitude = number(require(j, path, "amplitude"), path + ".amplitude");
    // Which proxy: named, else its input action's proxy, else the only proxy there is.
    if (const json* p = find(j, "proxy")) {
      s.proxy = string(*p, path + ".proxy");
    } else if (const json* a = find(j, "action")) {
      const long action = integer(*a, path + ".action");
      const json* input = find(document, "input");
      const json* actions = input && input->is_object() ? find(*input, "actions") : nullptr;
      if (actions && actions->is_array() && action >= 0 && static_cast<std::size_t>(action) < actions->size() &&
          (*actions)[action].is_object() && (*actions)[action].contains("proxy") && (*actions)[action]["proxy"].is_string())
        s.proxy = (*actions)[action]["proxy"].get<std::string>();
    }
    if (s.proxy.empty()) {
      if (proxies.size() != 1) fail(path, "does not say which proxy it sculpts (add \"proxy\")");
      s.proxy = proxies.front().name;
    }
    bool known = false;
    for (const RenderProxy& p : proxies) known = known || p.name == s.proxy;
    if (!known) fail(path + ".proxy", "no proxy named \"" + s.proxy + "\"");
    return s;
  }

  RenderScene document(const json& root, const std::filesystem::path& folder) const {
    expectObject(root, "document");
    const json& format = require(root, "document", "format");
    if (!format.is_string() || format.get<std::string>() != "overcoat-painting")
      fail("format", "expected \"overcoat-painting\", got " + format.dump());
    const long version = integer(require(root, "document", "version"), "version");
    if (version != 1) fail("version", "version " + std::to_string(version) + " is not supported (this build reads version 1)");

    RenderScene scene;
    scene.sourcePath = file_;
    const json& cameras = expectArray(require(root, "document", "cameras"), "cameras");
    for (std::size_t i = 0; i < cameras.size(); ++i) {
      const std::string path = "cameras[" + std::to_string(i) + "]";
      RenderCamera c = camera(cameras[i], path);
      if (scene.findCamera(c.name)) fail(path + ".name", "a second camera named \"" + c.name + "\"");
      scene.cameras.push_back(std::move(c));
    }
    const json& strokes = expectArray(require(root, "document", "strokes"), "strokes");
    scene.strokes.reserve(strokes.size());
    for (std::size_t i = 0; i < strokes.size(); ++i)
      scene.strokes.push_back(stroke(strokes[i], "strokes[" + std::to_string(i) + "]"));
    if (const json* proxies = find(root, "proxies")) {
      expectArray(*proxies, "proxies");
      for (std::size_t i = 0; i < proxies->size(); ++i) {
        const std::string path = "proxies[" + std::to_string(i) + "]";
        RenderProxy p = proxy((*proxies)[i], path, folder);
        for (const RenderProxy& q : scene.proxies)
          if (q.name == p.name) fail(path + ".name", "a second proxy named \"" + p.name + "\"");
        scene.proxies.push_back(std::move(p));
      }
    }
    if (const json* sculpts = find(root, "sculpts")) {
      expectArray(*sculpts, "sculpts");
      for (std::size_t i = 0; i < sculpts->size(); ++i)
        scene.sculpts.push_back(sculpt((*sculpts)[i], "sculpts[" + std::to_string(i) + "]", root, scene.proxies));
    }
    return scene;
  }

 private:
  std::string file_;
};

// "line L, column C" of a byte offset, for JSON syntax errors.
std::string lineColumn(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

RenderScene parseRenderScene(const std::string& text, const std::string& file, const std::string& folder) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    // e.what() repeats the position; keep only nlohmann's description after the colon.
    std::string what = e.what();
    const std::size_t colon = what.rfind(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    throw FormatError(file, lineColumn(text, e.byte > 0 ? e.byte - 1 : 0), "invalid JSON: " + what);
  }
  return PaintingReader(file).document(root, std::filesystem::path(folder));
}

RenderScene loadRenderScene(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw IoError(path, "", "no such file");
  if (fs::is_directory(path, ec)) throw IoError(path, "", "is a directory, not a painting file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, "", "cannot be opened for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError(path, "", "read failed");
  const fs::path folder = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  return parseRenderScene(text.str(), path, folder.string());
}

}  // namespace overcoat
