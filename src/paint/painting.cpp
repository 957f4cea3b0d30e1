#include "paint/painting.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string_view>

#include "util/document_writer.h"
#include "util/durable_file.h"
#include "util/json_reader.h"
#include "util/streamed_json.h"
#include "util/error.h"

namespace overcoat {
namespace {

nlohmann::json vec3Array(const std::vector<Vec3>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const Vec3& p : v) a.push_back({p.x(), p.y(), p.z()});
  return a;
}

// n points of at most kMaxCoordinate a coordinate (world units).
std::vector<Vec3> readVec3Array(const JsonReader& r, std::size_t n) {
  r.arraySize(n, n);
  std::vector<Vec3> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = r.element(i).vec3In(-kMaxCoordinate, kMaxCoordinate);
  return out;
}


// Proxy file as written into a painting in `folder`: relative to it where possible.
std::string relativeTo(const std::string& path, const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path absPath = fs::absolute(path, ec);
  const fs::path absFolder = fs::absolute(folder.empty() ? "." : folder, ec);
  const fs::path rel = absPath.lexically_normal().lexically_relative(absFolder.lexically_normal());
  return rel.empty() ? absPath.string() : rel.string();
}

// The pressure settings are written only where they differ from the defaults, so files
// from before they existed save unchanged.
// A brush tip image is written relative to the painting's folder, as proxy files are.
nlohmann::json brushToJson(const Brush& b, const std::string& folder) {
  nlohmann::json j = {{"color", b.color}, {"width_px", b.widthPixels}, {"shape", b.shape}};
  const Brush defaults;
  if (b.pressureToWidth != defaults.pressureToWidth) j["pressure_to_width"] = b.pressureToWidth;
  if (b.pressureToOpacity != defaults.pressureToOpacity) j["pressure_to_opacity"] = b.pressureToOpacity;
  if (!b.tip.empty()) j["tip"] = relativeTo(b.tip, folder);
  return j;
}

// `keys`: what the object may hold (a version-1 stroke brush may not hold the optional
// pressure_to_width / pressure_to_opacity, which version 2 added).
// A tip file need not exist: the painting opens, and drawing it says what is missing.
Brush readBrush(const JsonReader& r, std::initializer_list<const char*> keys, const std::string& folder) {
  if (r.has("tip") && std::find(keys.begin(), keys.end(), std::string_view("tip")) == keys.end())
    r.member("tip").fail("brush tip images came with version 3");
  r.allowOnly(keys);
  Brush b;
  const std::vector<double> color = r.member("color").numbersIn(4, 0.0, 1.0);
  for (std::size_t k = 0; k < 4; ++k) b.color[k] = color[k];
  b.widthPixels = r.member("width_px").numberIn(0.0, 1e5);
  b.shape = r.member("shape").choice({"round", "soft", "flat", "bristle", "square", "round_hard", "round_soft"});
  if (auto k = r.optionalMember("pressure_to_width")) b.pressureToWidth = k->numberIn(0.0, 1.0);
  if (auto k = r.optionalMember("pressure_to_opacity")) b.pressureToOpacity = k->numberIn(0.0, 1.0);
  if (auto tip = r.optionalMember("tip")) {
    if (tip->string().empty()) tip->fail("the brush tip file name is empty");
    b.tip = resolveFileIn(folder, tip->string());
  }
  return b;
}

nlohmann::json settingsToJson(const PaintSettings& s, const std::string& folder) {
  nlohmann::json j = {{"tool", paintToolName(s.tool)},
          {"level", s.level},
          {"end_level", s.endLevel},
          {"jitter", {{"amount", s.jitter.amount}, {"per", jitterPerName(s.jitter.per)}, {"seed", s.jitter.seed}}},
          {"sculpt_height", s.sculptHeightWorld},
          {"sculpt_radius", s.sculptRadiusWorld},
          {"brush", brushToJson(s.brush, folder)},
          {"pressure_from_speed", s.pressureFromSpeed}};
  // Written only where it is not the default, so older files save unchanged.
  if (s.depthOffsetWorld != kDefaultDepthOffsetWorld) j["depth_offset"] = s.depthOffsetWorld;
  if (s.splatOrder != kDefaultSplatOrder) j["splat_order"] = splatOrderName(s.splatOrder);
  return j;
}

LevelJitter readJitter(const JsonReader& r) {
  r.allowOnly({"amount", "per", "seed"});
  LevelJitter j;
  j.amount = r.member("amount").numberIn(0.0, 1e12);
  j.per = r.member("per").choice({"stroke", "point"}) == "stroke" ? JitterPer::Stroke : JitterPer::Point;
  j.seed = static_cast<std::uint64_t>(r.member("seed").integer(0, 9007199254740992LL));
  return j;
}

PaintSettings readSettings(const JsonReader& r, const std::string& folder, long long version) {
  r.allowOnly({"tool", "level", "end_level", "jitter", "sculpt_height", "sculpt_radius", "brush",
               "pressure_from_speed", "depth_offset", "splat_order"});
  PaintSettings s;
  const JsonReader tool = r.member("tool");
  parsePaintTool(tool.choice({"level_set", "hair", "feather", "sculpt", "erase", "pin"}), s.tool);
  if (s.tool == PaintTool::Pin && version < 3) tool.fail("the pin tool came with version 3");
  s.level = r.member("level").numberIn(-kMaxCoordinate, kMaxCoordinate);
  s.endLevel = r.member("end_level").numberIn(-kMaxCoordinate, kMaxCoordinate);
  s.jitter = readJitter(r.member("jitter"));
  s.sculptRadiusWorld = r.member("sculpt_radius").numberIn(1e-12, kMaxCoordinate);
  const JsonReader height = r.member("sculpt_height");
  s.sculptHeightWorld = height.numberIn(-kMaxCoordinate, kMaxCoordinate);
  if (!(std::abs(s.sculptHeightWorld) < s.sculptRadiusWorld))
    height.fail("the sculpt height must be below the sculpt radius in magnitude");
  s.brush = version == 2 ? readBrush(r.member("brush"), {"color", "width_px", "shape", "pressure_to_width", "pressure_to_opacity"}, folder)
                         : readBrush(r.member("brush"), {"color", "width_px", "shape", "pressure_to_width", "pressure_to_opacity", "tip"}, folder);
  s.pressureFromSpeed = r.member("pressure_from_speed").boolean();
  if (auto c = r.optionalMember("depth_offset")) s.depthOffsetWorld = c->numberIn(0.0, 1e12);
  if (auto o = r.optionalMember("splat_order")) parseSplatOrder(o->choice({"painting_ray", "view_axis"}), s.splatOrder);
  return s;
}

nlohmann::json sculptToJson(const PaintingSculpt& s) {
  return {{"action", s.action},
          {"proxy", s.proxy},
          {"points", vec3Array(s.pointsWorld)},
          {"radius", s.radius},
          {"amplitude", s.amplitude},
          {"height", s.height},
          {"level", s.level}};
}

nlohmann::json strokeToJson(const PaintingStroke& s, const std::string& folder) {
  nlohmann::json screen = nlohmann::json::array();
  for (const Vec2& p : s.sPixels) screen.push_back({p.x(), p.y()});
  nlohmann::json j = {{"action", s.action},
                      {"seq", s.seq},
                      {"piece", s.piece},
                      {"pieces", s.pieces},
                      {"proxy", s.proxy},
                      {"camera", s.camera},
                      {"tool", toolName(s.tool.tool)}};
  if (s.tool.tool == EmbedTool::LevelSet)
    j["level"] = s.tool.level;
  else
    j["levels"] = {s.tool.level, s.tool.endLevel};
  j["jitter"] = {{"amount", s.tool.jitter.amount}, {"per", jitterPerName(s.tool.jitter.per)}, {"seed", s.tool.jitter.seed}};
  j["brush"] = brushToJson(s.brush, folder);
  j["color"] = s.brush.color;
  j["opacity"] = s.brush.color[3];
  j["points"] = vec3Array(s.pointsWorld);
  j["rays"] = vec3Array(s.rays);
  j["width"] = s.widthWorld;
  j["pressure"] = s.pressure;
  j["screen_points"] = screen;
  return j;
}

nlohmann::json brushesToJson(const Painting& painting, const std::string& folder) {
  nlohmann::json brushes = nlohmann::json::array();
  for (const NamedBrush& b : painting.brushes) {
    nlohmann::json j = brushToJson(b.brush, folder);
    j["name"] = b.name;
    brushes.push_back(std::move(j));
  }
  return brushes;
}

// The input script without its actions (which are written one by one).
nlohmann::json inputHeaderToJson(const Painting& painting, const std::string& folder) {
  InputScript header;
  header.seed = painting.input.seed;
  header.proxies = painting.input.proxies;
  header.cameras = painting.input.cameras;
  nlohmann::json j = inputScriptToJson(header, [&](const ScriptProxy& p) { return relativeTo(p.path, folder); });
  j.erase("actions");
  return j;
}

}  // namespace

nlohmann::json paintingToJson(const Painting& painting, const std::string& folder) {
  const auto proxyFile = [&](const ScriptProxy& p) { return relativeTo(p.path, folder); };
  const auto tipFile = [&](const std::string& path) { return relativeTo(path, folder); };
  const nlohmann::json input = inputScriptToJson(painting.input, proxyFile, tipFile);
  nlohmann::json sculpts = nlohmann::json::array();
  for (const PaintingSculpt& s : painting.sculpts) sculpts.push_back(sculptToJson(s));
  nlohmann::json strokes = nlohmann::json::array();
  for (const PaintingStroke& s : painting.strokes) strokes.push_back(strokeToJson(s, folder));
  return {{"format", "overcoat-painting"},
          {"version", kPaintingVersion},
          {"embedding", painting.embedding},
          {"input", input},
          {"proxies", input["proxies"]},
          {"cameras", input["cameras"]},
          {"sculpts", sculpts},
          {"strokes", strokes},
          {"brushes", brushesToJson(painting, folder)},
          {"settings", settingsToJson(painting.settings, folder)}};
}

void writePainting(const Painting& painting, const std::string& folder, DurableFile& file, DocumentEncoding encoding) {
  // What the strokes are checked against comes first, so that a reader can take each stroke
  // as it comes (loadPainting).
  DocumentWriter out(file, encoding);
  const nlohmann::json input = inputHeaderToJson(painting, folder);
  out.beginObject(10);
  out.key("format");
  out.value("overcoat-painting");
  out.key("version");
  out.value(kPaintingVersion);
  out.key("embedding");
  out.value(painting.embedding);
  out.key("brushes");
  out.value(brushesToJson(painting, folder));
  out.key("settings");
  out.value(settingsToJson(painting.settings, folder));
  out.key("proxies");
  out.value(input["proxies"]);
  out.key("cameras");
  out.value(input["cameras"]);
  out.key("input");
  out.beginObject(input.size() + 1);
  for (const char* key : {"format", "version", "seed", "proxies", "cameras"})
    if (input.contains(key)) {
      out.key(key);
      out.value(input[key]);
    }
  const auto tipFile = [&](const std::string& path) { return relativeTo(path, folder); };
  out.key("actions");
  out.beginArray(painting.input.actions.size());
  for (const ScriptAction& a : painting.input.actions) out.value(scriptActionToJson(a, tipFile));
  out.end();
  out.end();
  out.key("sculpts");
  out.beginArray(painting.sculpts.size());
  for (const PaintingSculpt& s : painting.sculpts) out.value(sculptToJson(s));
  out.end();
  out.key("strokes");
  out.beginArray(painting.strokes.size());
  for (const PaintingStroke& s : painting.strokes) out.value(strokeToJson(s, folder));
  out.end();
  out.end();
  out.finish();
}

void savePainting(const Painting& painting, const std::string& path) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  DurableFile file(path);
  writePainting(painting, folder.empty() ? "." : folder, file, documentEncodingFor(path));
  file.commit();
}

namespace {

// Paintings are documents of any size: their input may hold far more actions than a script
// written by hand (paint/input_script.h keeps 100,000 for those).
constexpr std::size_t kMaxPaintingActions = 10'000'000;

// Which arrays loadPainting streams, in readJsonFileStreamed's list.
enum StreamedArray : std::size_t { kActions, kSculpts, kStrokes };

// Reads a painting from its document, or element by element as the document is read: an
// action, sculpt or stroke is taken as soon as what it is checked against has been read
// (the format and version, the input's proxies and cameras, for strokes the whole input).
// A file written in another key order (nlohmann sorts keys) leaves its elements in the
// document, and they are read at the end.
class PaintingReader {
 public:
  PaintingReader(std::string file, std::string folder) : file_(std::move(file)), folder_(std::move(folder)) {
    limits_.minProxies = 0;  // a new document has no proxy and no view yet
    limits_.minCameras = 0;
    limits_.maxActions = kMaxPaintingActions;
  }

  bool take(std::size_t array, std::size_t index, const nlohmann::json& element, const nlohmann::json& partial) {
    if (!partial.is_object() || !readRoot(partial, false)) return false;
    if (array == kActions) return takeAction(index, element, partial);
    const auto input = partial.find("input");
    if (input == partial.end()) return false;
    if (!inputDone_) finishInput(*input);
    if (array == kSculpts) {
      const JsonReader r(element, file_, "sculpts[" + std::to_string(index) + "]");
      painting_.sculpts.push_back(readSculpt(r));
    } else {
      const JsonReader r(element, file_, "strokes[" + std::to_string(index) + "]");
      painting_.strokes.push_back(readStroke(r));
    }
    return true;
  }

  // The document as read, less the elements taken.
  Painting finish(const nlohmann::json& document) {
    readRoot(document, true);
    const JsonReader root(document, file_, "");
    if (!inputDone_) finishInput(root.member("input").value());
    // The proxies and cameras repeat the input's: validated the same way, and must agree.
    const nlohmann::json scene = {{"format", "overcoat-input"},
                                  {"version", 1},
                                  {"proxies", root.member("proxies").value()},
                                  {"cameras", root.member("cameras").value()}};
    const InputScript sceneScript = parseInputScriptHeader(JsonReader(scene, file_, ""), folder_, false, limits_);
    if (sceneScript.proxies.size() != painting_.input.proxies.size())
      root.member("proxies").fail("does not match input.proxies");
    for (std::size_t i = 0; i < sceneScript.proxies.size(); ++i)
      if (sceneScript.proxies[i].name != painting_.input.proxies[i].name)
        root.member("proxies").element(i).fail("does not match input.proxies[" + std::to_string(i) + "]");
    if (sceneScript.cameras.size() != painting_.input.cameras.size())
      root.member("cameras").fail("does not match input.cameras");
    for (std::size_t i = 0; i < sceneScript.cameras.size(); ++i)
      if (sceneScript.cameras[i].name != painting_.input.cameras[i].name)
        root.member("cameras").element(i).fail("does not match input.cameras[" + std::to_string(i) + "]");

    // Elements not taken are in the document (all of an array's or none).
    const JsonReader sculpts = root.member("sculpts");
    for (std::size_t i = 0, n = sculpts.arraySize(); i < n; ++i) painting_.sculpts.push_back(readSculpt(sculpts.element(i)));
    const JsonReader strokes = root.member("strokes");
    for (std::size_t i = 0, n = strokes.arraySize(); i < n; ++i) painting_.strokes.push_back(readStroke(strokes.element(i)));

    if (version_ >= 2) {
      const JsonReader brushes = root.member("brushes");
      for (std::size_t i = 0, n = brushes.arraySize(0, 10000); i < n; ++i) {
        const JsonReader r = brushes.element(i);
        NamedBrush b;
        b.brush = version_ == 2 ? readBrush(r, {"name", "color", "width_px", "shape", "pressure_to_width", "pressure_to_opacity"}, folder_)
                                : readBrush(r, {"name", "color", "width_px", "shape", "pressure_to_width", "pressure_to_opacity", "tip"}, folder_);
        const JsonReader name = r.member("name");
        b.name = name.string();
        if (b.name.empty()) name.fail("a brush name must not be empty");
        for (const NamedBrush& other : painting_.brushes)
          if (other.name == b.name) name.fail("duplicate brush name '" + b.name + "'");
        painting_.brushes.push_back(std::move(b));
      }
      painting_.settings = readSettings(root.member("settings"), folder_, version_);
    }
    return std::move(painting_);
  }

 private:
  // The format and the version; at the end, also the keys and the embedding. False while
  // the document read so far has not got them.
  bool readRoot(const nlohmann::json& document, bool complete) {
    if (versionRead_ && !complete) return true;
    const JsonReader root(document, file_, "");
    if (!complete && (!document.contains("format") || !document.contains("version"))) return false;
    const JsonReader format = root.member("format");
    if (format.string() != "overcoat-painting")
      format.fail("expected \"overcoat-painting\", found \"" + format.string() + "\"");
    const JsonReader versionField = root.member("version");
    const long long version = versionField.integer(0, 1LL << 40);
    const std::string reads = "this build reads versions " + std::to_string(kOldestPaintingVersion) + " to " +
                              std::to_string(kPaintingVersion);
    if (version > kPaintingVersion)
      versionField.fail("version " + std::to_string(version) + " was written by a newer OverCoat-VDB (" + reads + ")");
    if (version < kOldestPaintingVersion)
      versionField.fail("unsupported version " + std::to_string(version) + " (" + reads + ")");
    version_ = version;
    painting_.loadedVersion = static_cast<int>(version);
    versionRead_ = true;
    // The keys read so far now, the rest at the end: a wrong key is reported before the
    // elements after it.
    if (version == 1)
      root.allowOnly({"format", "version", "embedding", "input", "proxies", "cameras", "sculpts", "strokes"});
    else
      root.allowOnly({"format", "version", "embedding", "input", "proxies", "cameras", "sculpts", "strokes", "brushes",
                      "settings"});
    if (complete || document.contains("embedding"))
      painting_.embedding = root.member("embedding").choice({"exact", "cached"});
    return true;
  }

  bool takeAction(std::size_t index, const nlohmann::json& element, const nlohmann::json& partial) {
    if (!inputHeaderRead_) {
      const auto input = partial.find("input");
      if (input == partial.end() || !input->is_object()) return false;
      for (const char* key : {"format", "version", "proxies", "cameras"})
        if (!input->contains(key)) return false;
      const JsonReader header(*input, file_, "input");
      header.allowOnly({"format", "version", "seed", "proxies", "cameras", "actions"});
      painting_.input = parseInputScriptHeader(header, folder_, false, limits_);
      inputHeaderRead_ = true;
    }
    const JsonReader r(element, file_, "input.actions[" + std::to_string(index) + "]");
    if (index >= limits_.maxActions)
      r.fail("a painting holds at most " + std::to_string(limits_.maxActions) + " actions");
    bool seedGiven = false;
    painting_.input.actions.push_back(parseScriptAction(r, painting_.input, folder_, false, limits_, seedGiven));
    seedGiven_.push_back(seedGiven);
    return true;
  }

  // The input, once it is complete: its header if not yet read, the seed (which may come
  // after the actions), the actions not taken, and the derived stroke seeds.
  void finishInput(const nlohmann::json& inputJson) {
    const JsonReader input(inputJson, file_, "input");
    input.allowOnly({"format", "version", "seed", "proxies", "cameras", "actions"});
    if (!inputHeaderRead_) {
      painting_.input = parseInputScriptHeader(input, folder_, false, limits_);
      inputHeaderRead_ = true;
    }
    painting_.input.file = file_;
    if (auto seed = input.optionalMember("seed")) painting_.input.seed = parseScriptSeed(*seed);
    const JsonReader actions = input.member("actions");
    const std::size_t n = actions.arraySize(0, limits_.maxActions - painting_.input.actions.size());
    for (std::size_t i = 0; i < n; ++i) {
      bool seedGiven = false;
      painting_.input.actions.push_back(
          parseScriptAction(actions.element(i), painting_.input, folder_, false, limits_, seedGiven));
      seedGiven_.push_back(seedGiven);
    }
    deriveStrokeSeeds(painting_.input, seedGiven_);
    inputDone_ = true;
  }

  std::size_t readAction(const JsonReader& r) const {
    const std::size_t actions = painting_.input.actions.size();
    const auto a = static_cast<std::size_t>(r.integer(0, 1LL << 40));
    if (a >= actions) r.fail("no such input action (the input has " + std::to_string(actions) + ")");
    return a;
  }

  std::string readProxy(const JsonReader& r) const {
    const std::string name = r.string();
    if (!painting_.input.findProxy(name)) r.fail("unknown proxy '" + name + "'");
    return name;
  }

  PaintingSculpt readSculpt(const JsonReader& r) const {
    r.allowOnly({"action", "proxy", "points", "radius", "amplitude", "height", "level"});
    PaintingSculpt s;
    s.action = readAction(r.member("action"));
    s.proxy = readProxy(r.member("proxy"));
    const JsonReader points = r.member("points");
    s.pointsWorld = readVec3Array(points, points.arraySize(1));
    s.radius = r.member("radius").numberIn(1e-12, kMaxCoordinate);
    s.amplitude = r.member("amplitude").numberIn(-kMaxCoordinate, kMaxCoordinate);
    s.height = r.member("height").numberIn(-kMaxCoordinate, kMaxCoordinate);
    s.level = r.member("level").numberIn(-kMaxCoordinate, kMaxCoordinate);
    return s;
  }

  PaintingStroke readStroke(const JsonReader& r) const {
    r.allowOnly({"action", "seq", "piece", "pieces", "proxy", "camera", "tool", "level", "levels", "jitter", "brush",
                 "color", "opacity", "points", "rays", "width", "pressure", "screen_points"});
    PaintingStroke s;
    s.action = readAction(r.member("action"));
    s.seq = static_cast<std::size_t>(r.member("seq").integer(0, 1LL << 40));
    s.pieces = static_cast<std::size_t>(r.member("pieces").integer(1, 1LL << 40));
    s.piece = static_cast<std::size_t>(r.member("piece").integer(0, static_cast<long long>(s.pieces) - 1));
    s.proxy = readProxy(r.member("proxy"));
    const JsonReader camera = r.member("camera");
    s.camera = camera.string();
    if (!painting_.input.findCamera(s.camera)) camera.fail("unknown camera '" + s.camera + "'");
    s.tool.tool = *parseTool(r.member("tool").choice({"level_set", "hair", "feather"}));
    if (s.tool.tool == EmbedTool::LevelSet) {
      s.tool.level = r.member("level").numberIn(-kMaxCoordinate, kMaxCoordinate);
    } else {
      const std::vector<double> levels = r.member("levels").numbersIn(2, -kMaxCoordinate, kMaxCoordinate);
      s.tool.level = levels[0];
      s.tool.endLevel = levels[1];
    }
    s.tool.jitter = readJitter(r.member("jitter"));
    s.brush = version_ == 1 ? readBrush(r.member("brush"), {"color", "width_px", "shape"}, folder_)
              : version_ == 2 ? readBrush(r.member("brush"), {"color", "width_px", "shape", "pressure_to_width", "pressure_to_opacity"}, folder_)
                              : readBrush(r.member("brush"), {"color", "width_px", "shape", "pressure_to_width", "pressure_to_opacity", "tip"}, folder_);
    const std::vector<double> topColor = r.member("color").numbersIn(4, 0.0, 1.0);
    for (std::size_t k = 0; k < 4; ++k)
      if (topColor[k] != s.brush.color[k]) r.member("color").fail("does not match brush.color");
    if (r.member("opacity").numberIn(0.0, 1.0) != s.brush.color[3]) r.member("opacity").fail("does not match color[3]");

    const JsonReader points = r.member("points");
    const std::size_t count = points.arraySize(1, 10'000'000);
    s.pointsWorld = readVec3Array(points, count);
    const JsonReader rays = r.member("rays");
    s.rays = readVec3Array(rays, count);
    for (std::size_t k = 0; k < count; ++k)
      if (std::abs(s.rays[k].norm() - 1.0) > 1e-6) rays.element(k).fail("a ray direction must have unit length");
    s.widthWorld = r.member("width").numbersIn(count, 0.0, kMaxCoordinate);
    s.pressure = r.member("pressure").numbersIn(count, 0.0, 1.0);
    const JsonReader screen = r.member("screen_points");
    screen.arraySize(count, count);
    s.sPixels.reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
      const std::vector<double> xy = screen.element(k).numbersIn(2, -kMaxCoordinate, kMaxCoordinate);
      s.sPixels.emplace_back(xy[0], xy[1]);
    }
    return s;
  }

  std::string file_, folder_;
  InputScriptLimits limits_;
  Painting painting_;
  long long version_ = kPaintingVersion;
  bool versionRead_ = false, inputHeaderRead_ = false, inputDone_ = false;
  std::vector<bool> seedGiven_;  // per input action
};

}  // namespace

Painting parsePainting(const nlohmann::json& json, const std::string& file, const std::string& folder) {
  PaintingReader reader(file, folder);
  return reader.finish(json);
}

Painting loadPainting(const std::string& path, Interrupter* interrupter) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  PaintingReader reader(path, folder.empty() ? "." : folder);
  const nlohmann::json document = readJsonFileStreamed(
      path, {{"input", "actions"}, {"sculpts"}, {"strokes"}},
      [&](std::size_t array, std::size_t index, nlohmann::json& element, const nlohmann::json& partial) {
        return reader.take(array, index, element, partial);
      },
      interrupter);
  return reader.finish(document);
}

}  // namespace overcoat
