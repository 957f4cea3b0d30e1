#pragma once
// The input script (format "overcoat-input", version 1): proxies, cameras and the 2D
// painting actions to replay (issue 4; docs/file-format.md). File paths inside it are
// relative to the script's folder.

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geometry/camera.h"
#include "embed/embed_tool.h"
#include "paint/brush.h"
#include "util/json_reader.h"

namespace overcoat {

// The largest coordinate, level, height or radius a script or painting holds, pixels or
// world units: anything larger is a typo, and beyond what the renderer's floats and the
// cache's voxels keep.
inline constexpr double kMaxCoordinate = 1e7;

struct ScriptProxy {
  std::string name;
  std::string file;                       // as written in the script
  std::string path;                       // resolved: the script's folder joined with file
  Mat4 worldFromMesh = Mat4::Identity();  // column-major
  bool visible = true;                    // drawn in previews; hidden proxies still hold strokes
  bool missing = false;                   // not saved: the file was not found when loaded
};

struct ScriptCamera {
  std::string name;
  Camera camera;
};

enum class ActionType { Stroke, Sculpt };

struct ScriptAction {
  ActionType type = ActionType::Stroke;
  std::string camera;                // a ScriptCamera name
  std::string proxy;                 // a ScriptProxy name
  std::vector<Vec2> sPixels;         // pixels, origin top-left, y down
  std::vector<double> pressure;      // 0..1, one per point (1 where the script gave none)
  // Stroke: the tool (level or start/end levels, jitter) and the brush.
  ToolSettings tool;
  bool hasJitter = false;            // the script gave a "jitter" object
  Brush brush;
  bool pinned = false;               // stroke: sculpts leave it where it is (paint/sculpt_carry.h)
  // Sculpt: tool.level is the level the centerline is embedded on.
  double heightWorld = 0.0;          // along the outward gradient; negative sculpts inward
  double radiusWorld = 0.0;
};

struct InputScript {
  std::string file;                  // where it was read from ("" when built in memory)
  // Whence strokes without a jitter seed of their own derive theirs (paint/stroke_seed.h).
  std::uint64_t seed = 1;
  std::vector<ScriptProxy> proxies;
  std::vector<ScriptCamera> cameras;
  std::vector<ScriptAction> actions;

  const ScriptProxy* findProxy(const std::string& name) const;
  const ScriptCamera* findCamera(const std::string& name) const;
};

// Limits that keep hostile scripts from exhausting memory.
struct InputScriptLimits {
  std::size_t maxActions = 100000;
  std::size_t maxPointsPerAction = 100000;
  std::size_t minProxies = 1;         // a painting may have none yet (a new document)
  std::size_t maxProxies = 1000;
  std::size_t minCameras = 1;         // likewise: a new document has no view yet
  std::size_t maxCameras = 1000;
};

// Reads and validates a script. Throws IoError for an unreadable script, FormatError naming
// the file, the JSON path and the problem for anything else: malformed JSON, a wrong
// format or version, unknown or missing keys, wrong types, non-finite or out-of-range
// numbers, duplicate or unknown names, a proxy file that does not exist.
InputScript loadInputScript(const std::string& path, const InputScriptLimits& limits = {});

// Validates an already parsed script. `file` names it in errors; relative proxy files are
// resolved against `folder`; `pathPrefix` is prepended to JSON paths (e.g. "input" inside
// a painting); checkFiles: whether proxy files must exist.
InputScript parseInputScript(const nlohmann::json& json, const std::string& file, const std::string& folder,
                             bool checkFiles = true, const std::string& pathPrefix = "",
                             const InputScriptLimits& limits = {});

// The pieces of parseInputScript, for a reader that has the actions one at a time (a
// painting streams its input's actions; paint/painting.h):
// - the script without its actions: format, version, seed, proxies, cameras (the seed as far
//   as it is known: a seed read later must be set before deriveStrokeSeeds);
// - one action, checked against the script's proxies and cameras (seedGiven: whether its
//   jitter named a seed);
// - the seeds of the strokes that named none, from the script's seed (seedGiven per action).
InputScript parseInputScriptHeader(const JsonReader& root, const std::string& folder, bool checkFiles,
                                   const InputScriptLimits& limits);
ScriptAction parseScriptAction(const JsonReader& r, const InputScript& script, const std::string& folder,
                               bool checkFiles, const InputScriptLimits& limits, bool& seedGiven);
void deriveStrokeSeeds(InputScript& script, const std::vector<bool>& seedGiven);
// The script's seed member, as parseInputScriptHeader reads it.
std::uint64_t parseScriptSeed(const JsonReader& r);

// The script as JSON (version 1), proxy files written as `proxyFile(proxy)` and brush tip
// images as `tipFile(absolute path)` (by default as they are).
nlohmann::json inputScriptToJson(
    const InputScript& script, const std::function<std::string(const ScriptProxy&)>& proxyFile,
    const std::function<std::string(const std::string&)>& tipFile = [](const std::string& path) { return path; });

// One action as inputScriptToJson writes it.
nlohmann::json scriptActionToJson(const ScriptAction& action, const std::function<std::string(const std::string&)>& tipFile);

// `name` as a file of `folder`: itself when absolute, else folder/name; made absolute and
// normalised.
std::string resolveFileIn(const std::string& folder, const std::string& name);

// Why `worldFromMesh` cannot be a proxy transform ("" when it can): its bottom row must be
// 0 0 0 1 (affine) and its 3x3 part invertible.
std::string transformProblem(const Mat4& worldFromMesh);

// JSON of a camera as the script writes it (also used by the painting).
nlohmann::json cameraToJson(const ScriptCamera& camera);

}  // namespace overcoat
