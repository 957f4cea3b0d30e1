#include "paint/input_script.h"

#include <cmath>
#include <filesystem>
#include <set>

#include "util/json_reader.h"
#include "paint/stroke_seed.h"
#include "util/error.h"

namespace overcoat {
namespace {

std::string nameOf(const JsonReader& r) {
  const std::string s = r.string();
  if (s.empty()) r.fail("a name must not be empty");
  return s;
}

Camera parseCamera(const JsonReader& r) {
  r.allowOnly({"name", "eye", "target", "up", "projection", "fov_y_deg", "ortho_height", "width", "height"});
  Camera c;
  c.eye = r.member("eye").vec3In(-kMaxCoordinate, kMaxCoordinate);
  c.target = r.member("target").vec3In(-kMaxCoordinate, kMaxCoordinate);
  if (auto up = r.optionalMember("up")) c.up = up->vec3In(-kMaxCoordinate, kMaxCoordinate);
  const std::string projection = r.member("projection").choice({"perspective", "orthographic"});
  c.projection = projection == "perspective" ? Projection::Perspective : Projection::Orthographic;
  // The other projection's parameter may be given too (and is kept), but the active one
  // is required.
  if (auto fov = r.optionalMember("fov_y_deg")) c.fovYDeg = fov->numberIn(1e-6, 179.999);
  else if (c.projection == Projection::Perspective) r.member("fov_y_deg");
  if (auto h = r.optionalMember("ortho_height")) c.orthoHeight = h->numberIn(1e-12, kMaxCoordinate);
  else if (c.projection == Projection::Orthographic) r.member("ortho_height");
  c.widthPixels = static_cast<int>(r.member("width").integer(1, 65536));
  c.heightPixels = static_cast<int>(r.member("height").integer(1, 65536));
  try {
    c.validate("camera");
  } catch (const ArgumentError& e) {
    r.fail(e.problem());
  }
  return c;
}

Mat4 parseTransform(const JsonReader& r) {
  const std::vector<double> v = r.numbersIn(16, -kMaxCoordinate, kMaxCoordinate);
  Mat4 m;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) m(row, col) = v[static_cast<std::size_t>(col * 4 + row)];
  const std::string problem = transformProblem(m);
  if (!problem.empty()) r.fail(problem);
  return m;
}

void parsePoints(const JsonReader& r, ScriptAction& a, const InputScriptLimits& limits) {
  const std::size_t n = r.arraySize(1, limits.maxPointsPerAction);
  a.sPixels.resize(n);
  a.pressure.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const JsonReader p = r.element(i);
    const std::size_t k = p.arraySize(2, 3);
    a.sPixels[i] = Vec2(p.element(0).numberIn(-kMaxCoordinate, kMaxCoordinate),
                        p.element(1).numberIn(-kMaxCoordinate, kMaxCoordinate));
    a.pressure[i] = k == 3 ? p.element(2).numberIn(0.0, 1.0) : 1.0;
  }
}

Brush parseBrush(const JsonReader& r, const std::string& folder, bool checkFiles) {
  r.allowOnly({"color", "width_px", "shape", "pressure_to_width", "pressure_to_opacity", "tip"});
  Brush b;
  const JsonReader color = r.member("color");
  color.arraySize(4, 4);
  for (std::size_t i = 0; i < 4; ++i) b.color[i] = color.element(i).numberIn(0.0, 1.0);
  b.widthPixels = r.member("width_px").numberIn(0.0, 1e5);
  if (auto shape = r.optionalMember("shape")) b.shape = shape->choice({"round", "soft", "flat", "bristle", "square", "round_hard", "round_soft"});
  if (auto k = r.optionalMember("pressure_to_width")) b.pressureToWidth = k->numberIn(0.0, 1.0);
  if (auto k = r.optionalMember("pressure_to_opacity")) b.pressureToOpacity = k->numberIn(0.0, 1.0);
  if (auto tip = r.optionalMember("tip")) {
    const std::string name = tip->string();
    if (name.empty()) tip->fail("the brush tip file name is empty");
    b.tip = resolveFileIn(folder, name);
    std::error_code ec;
    if (checkFiles && !std::filesystem::is_regular_file(b.tip, ec))
      throw IoError(tip->file(), tip->path(), "brush tip file '" + name + "' not found (looked for " + b.tip + ")");
  }
  return b;
}

// JSON numbers are doubles to most tools: seeds up to 2^53 survive a round trip.
std::uint64_t parseSeed(const JsonReader& r) { return static_cast<std::uint64_t>(r.integer(0, 9007199254740992LL)); }

// `seedGiven`: whether the object named its seed (else the stroke's own is derived).
LevelJitter parseJitter(const JsonReader& r, bool& seedGiven) {
  r.allowOnly({"amount", "per", "seed"});
  LevelJitter j;
  j.amount = r.member("amount").numberIn(0.0, kMaxCoordinate);
  if (auto per = r.optionalMember("per")) j.per = per->choice({"stroke", "point"}) == "stroke" ? JitterPer::Stroke : JitterPer::Point;
  const auto seed = r.optionalMember("seed");
  seedGiven = seed.has_value();
  if (seed) j.seed = parseSeed(*seed);
  return j;
}

}  // namespace

std::uint64_t parseScriptSeed(const JsonReader& r) { return parseSeed(r); }

std::string resolveFileIn(const std::string& folder, const std::string& name) {
  const std::filesystem::path p(name);
  std::error_code ec;
  const std::filesystem::path full = std::filesystem::absolute(p.is_absolute() ? p : std::filesystem::path(folder) / p, ec);
  return (ec ? p : full).lexically_normal().string();
}

const ScriptProxy* InputScript::findProxy(const std::string& name) const {
  for (const ScriptProxy& p : proxies)
    if (p.name == name) return &p;
  return nullptr;
}

const ScriptCamera* InputScript::findCamera(const std::string& name) const {
  for (const ScriptCamera& c : cameras)
    if (c.name == name) return &c;
  return nullptr;
}

ScriptAction parseScriptAction(const JsonReader& r, const InputScript& script, const std::string& folder, bool checkFiles,
                         const InputScriptLimits& limits, bool& seedGiven) {
  seedGiven = false;
  ScriptAction a;
  const std::string type = r.member("type").choice({"stroke", "sculpt"});
  a.type = type == "stroke" ? ActionType::Stroke : ActionType::Sculpt;
  if (a.type == ActionType::Sculpt) {
    r.allowOnly({"type", "camera", "proxy", "level", "height", "radius", "points"});
    a.tool.tool = EmbedTool::LevelSet;
    a.tool.level = r.member("level").numberIn(-kMaxCoordinate, kMaxCoordinate);
    a.radiusWorld = r.member("radius").numberIn(1e-12, kMaxCoordinate);
    const JsonReader height = r.member("height");
    a.heightWorld = height.numberIn(-kMaxCoordinate, kMaxCoordinate);
    // A kernel of radius R cannot move the surface by R (embed/sculpt_tool.h).
    if (std::abs(a.heightWorld) >= a.radiusWorld) height.fail("|height| must be below the radius");
  } else {
    const JsonReader toolName = r.member("tool");
    const std::string tool = toolName.choice({"level_set", "hair", "feather"});
    a.tool.tool = *parseTool(tool);
    if (a.tool.tool == EmbedTool::LevelSet) {
      r.allowOnly({"type", "camera", "proxy", "tool", "level", "jitter", "brush", "pinned", "points"});
      a.tool.level = r.member("level").numberIn(-kMaxCoordinate, kMaxCoordinate);
    } else {
      r.allowOnly({"type", "camera", "proxy", "tool", "levels", "jitter", "brush", "pinned", "points"});
      const std::vector<double> levels = r.member("levels").numbersIn(2, -kMaxCoordinate, kMaxCoordinate);
      a.tool.level = levels[0];
      a.tool.endLevel = levels[1];
    }
    if (auto jitter = r.optionalMember("jitter")) {
      a.tool.jitter = parseJitter(*jitter, seedGiven);
      a.hasJitter = true;
    }
    a.brush = parseBrush(r.member("brush"), folder, checkFiles);
    if (auto pinned = r.optionalMember("pinned")) a.pinned = pinned->boolean();
  }
  const JsonReader camera = r.member("camera");
  a.camera = camera.string();
  if (!script.findCamera(a.camera)) camera.fail("unknown camera '" + a.camera + "'");
  const JsonReader proxy = r.member("proxy");
  a.proxy = proxy.string();
  if (!script.findProxy(a.proxy)) proxy.fail("unknown proxy '" + a.proxy + "'");
  parsePoints(r.member("points"), a, limits);
  return a;
}


InputScript parseInputScriptHeader(const JsonReader& root, const std::string& folder, bool checkFiles,
                                   const InputScriptLimits& limits) {
  const JsonReader format = root.member("format");
  if (format.string() != "overcoat-input") format.fail("expected \"overcoat-input\", found \"" + format.string() + "\"");
  const JsonReader version = root.member("version");
  if (version.integer(0, 1LL << 40) != 1)
    version.fail("unsupported version " + version.value().dump() + " (this build reads version 1)");

  InputScript script;
  script.file = root.file();
  if (auto seed = root.optionalMember("seed")) script.seed = parseSeed(*seed);
  const JsonReader proxies = root.member("proxies");
  const std::size_t nProxies = proxies.arraySize(limits.minProxies, limits.maxProxies);
  for (std::size_t i = 0; i < nProxies; ++i) {
    const JsonReader r = proxies.element(i);
    r.allowOnly({"name", "file", "transform", "visible"});
    ScriptProxy p;
    const JsonReader name = r.member("name");
    p.name = nameOf(name);
    if (script.findProxy(p.name)) name.fail("duplicate proxy name '" + p.name + "'");
    const JsonReader fileField = r.member("file");
    p.file = fileField.string();
    if (p.file.empty()) fileField.fail("the file name is empty");
    p.path = resolveFileIn(folder, p.file);
    std::error_code ec;
    p.missing = !std::filesystem::is_regular_file(p.path, ec);
    if (checkFiles && p.missing)
      throw IoError(root.file(), fileField.path(), "mesh file '" + p.file + "' not found (looked for " + p.path + ")");
    if (auto t = r.optionalMember("transform")) p.worldFromMesh = parseTransform(*t);
    if (auto v = r.optionalMember("visible")) p.visible = v->boolean();
    script.proxies.push_back(std::move(p));
  }

  const JsonReader cameras = root.member("cameras");
  const std::size_t nCameras = cameras.arraySize(limits.minCameras, limits.maxCameras);
  for (std::size_t i = 0; i < nCameras; ++i) {
    const JsonReader r = cameras.element(i);
    ScriptCamera c;
    const JsonReader name = r.member("name");
    c.name = nameOf(name);
    if (script.findCamera(c.name)) name.fail("duplicate camera name '" + c.name + "'");
    c.camera = parseCamera(r);
    script.cameras.push_back(std::move(c));
  }
  return script;
}

void deriveStrokeSeeds(InputScript& script, const std::vector<bool>& seedGiven) {
  StrokeSeeder seeder(script.seed);
  for (std::size_t i = 0; i < script.actions.size(); ++i) {
    ScriptAction& a = script.actions[i];
    if (a.type != ActionType::Stroke) continue;
    const std::uint64_t derived = seeder.next(a);
    if (!seedGiven[i]) a.tool.jitter.seed = derived;
  }
}

InputScript parseInputScript(const nlohmann::json& json, const std::string& file, const std::string& folder,
                             bool checkFiles, const std::string& pathPrefix, const InputScriptLimits& limits) {
  const JsonReader root(json, file, pathPrefix);
  root.allowOnly({"format", "version", "seed", "proxies", "cameras", "actions"});
  InputScript script = parseInputScriptHeader(root, folder, checkFiles, limits);
  const JsonReader actions = root.member("actions");
  const std::size_t nActions = actions.arraySize(0, limits.maxActions);
  std::vector<bool> seedGiven(nActions, false);
  for (std::size_t i = 0; i < nActions; ++i) {
    bool given = false;
    script.actions.push_back(parseScriptAction(actions.element(i), script, folder, checkFiles, limits, given));
    seedGiven[i] = given;
  }
  deriveStrokeSeeds(script, seedGiven);
  return script;
}

InputScript loadInputScript(const std::string& path, const InputScriptLimits& limits) {
  const nlohmann::json json = readJsonFile(path);
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return parseInputScript(json, path, folder.empty() ? "." : folder, true, "", limits);
}

std::string transformProblem(const Mat4& m) {
  if (m(3, 0) != 0.0 || m(3, 1) != 0.0 || m(3, 2) != 0.0 || m(3, 3) != 1.0)
    return "the transform must be affine: its bottom row (elements 3, 7, 11, 15) must be 0 0 0 1";
  if (!(std::abs(m.topLeftCorner<3, 3>().determinant()) > 1e-12)) return "the transform is singular";
  return "";
}

nlohmann::json cameraToJson(const ScriptCamera& sc) {
  const Camera& c = sc.camera;
  return {{"name", sc.name},
          {"eye", {c.eye.x(), c.eye.y(), c.eye.z()}},
          {"target", {c.target.x(), c.target.y(), c.target.z()}},
          {"up", {c.up.x(), c.up.y(), c.up.z()}},
          {"projection", projectionName(c.projection)},
          {"fov_y_deg", c.fovYDeg},
          {"ortho_height", c.orthoHeight},
          {"width", c.widthPixels},
          {"height", c.heightPixels}};
}

nlohmann::json scriptActionToJson(const ScriptAction& a, const std::function<std::string(const std::string&)>& tipFile) {
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t i = 0; i < a.sPixels.size(); ++i) points.push_back({a.sPixels[i].x(), a.sPixels[i].y(), a.pressure[i]});
  nlohmann::json j = {{"type", a.type == ActionType::Stroke ? "stroke" : "sculpt"},
                      {"camera", a.camera},
                      {"proxy", a.proxy}};
  if (a.type == ActionType::Sculpt) {
    j["level"] = a.tool.level;
    j["height"] = a.heightWorld;
    j["radius"] = a.radiusWorld;
  } else {
    j["tool"] = toolName(a.tool.tool);
    if (a.tool.tool == EmbedTool::LevelSet)
      j["level"] = a.tool.level;
    else
      j["levels"] = {a.tool.level, a.tool.endLevel};
    if (a.hasJitter)
      j["jitter"] = {{"amount", a.tool.jitter.amount}, {"per", jitterPerName(a.tool.jitter.per)}, {"seed", a.tool.jitter.seed}};
    j["brush"] = {{"color", a.brush.color}, {"width_px", a.brush.widthPixels}, {"shape", a.brush.shape}};
    // Written only where not the defaults (brush.h), so older scripts save unchanged.
    const Brush defaults;
    if (a.brush.pressureToWidth != defaults.pressureToWidth) j["brush"]["pressure_to_width"] = a.brush.pressureToWidth;
    if (a.brush.pressureToOpacity != defaults.pressureToOpacity)
      j["brush"]["pressure_to_opacity"] = a.brush.pressureToOpacity;
    if (!a.brush.tip.empty()) j["brush"]["tip"] = tipFile(a.brush.tip);
    if (a.pinned) j["pinned"] = true;  // written only when pinned, as "visible"
  }
  j["points"] = points;
  return j;
}

nlohmann::json inputScriptToJson(const InputScript& script,
                                 const std::function<std::string(const ScriptProxy&)>& proxyFile,
                                 const std::function<std::string(const std::string&)>& tipFile) {
  nlohmann::json proxies = nlohmann::json::array();
  for (const ScriptProxy& p : script.proxies) {
    nlohmann::json transform = nlohmann::json::array();
    for (int col = 0; col < 4; ++col)
      for (int row = 0; row < 4; ++row) transform.push_back(p.worldFromMesh(row, col));
    nlohmann::json j = {{"name", p.name}, {"file", proxyFile(p)}, {"transform", transform}};
    if (!p.visible) j["visible"] = false;  // written only when hidden: version 1 readers stay happy
    proxies.push_back(std::move(j));
  }
  nlohmann::json cameras = nlohmann::json::array();
  for (const ScriptCamera& c : script.cameras) cameras.push_back(cameraToJson(c));
  nlohmann::json actions = nlohmann::json::array();
  for (const ScriptAction& a : script.actions) actions.push_back(scriptActionToJson(a, tipFile));
  nlohmann::json j = {{"format", "overcoat-input"}, {"version", 1}};
  if (script.seed != kDefaultPaintingSeed) j["seed"] = script.seed;  // older files save unchanged
  j["proxies"] = proxies;
  j["cameras"] = cameras;
  j["actions"] = actions;
  return j;
}

}  // namespace overcoat
