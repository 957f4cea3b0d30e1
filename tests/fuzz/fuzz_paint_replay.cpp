// libFuzzer target: what `overcoat paint` does with a small fuzzed script: load it, replay
// it on the exact field over tiny proxies (data/meshes box.obj, star.obj), and check the
// painting it makes reads back. Bounded in time by the script limits below.

#include <cstdint>
#include <cstdlib>

#include "fuzz_scratch.h"
#include "paint/painting.h"
#include "paint/script_replay.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const overcoat::fuzz::Scratch scratch("replay", {"box.obj", "star.obj"});
  const std::string path = scratch.write("script.json", data, size);
  if (path.empty()) return 0;
  overcoat::InputScriptLimits limits;  // the fuzzer's time bound, not the product's
  limits.maxActions = 4;
  limits.maxPointsPerAction = 32;
  limits.maxProxies = 2;
  limits.maxCameras = 2;
  overcoat::InputScript script;
  try {
    script = overcoat::loadInputScript(path, limits);
  } catch (const overcoat::Error&) {
    return 0;
  }
  // Only the tiny proxies in the scratch folder: any other file on this machine could be large.
  for (const overcoat::ScriptProxy& p : script.proxies)
    if (std::filesystem::path(p.path).parent_path() != scratch.folder() || p.path == path) return 0;
  // Refinement may grow a stroke to 4,096 points (the product's cap: a point 3 million
  // pixels off screen takes 0.5 s in the release build, but 111 s under ASan and
  // coverage; 9 s at 256). 64 keeps the cap's code path and an input within the timeout.
  overcoat::ReplayOptions options;
  options.embedder.refinement.maxPoints = 64;
  overcoat::ReplayResult result;
  try {
    result = overcoat::replayInputScript(script, options);
  } catch (const overcoat::Error&) {
    return 0;  // refused with a message naming the script and the action
  }
  const std::string folder = scratch.folder().string();
  try {
    (void)overcoat::parsePainting(overcoat::paintingToJson(result.painting, folder), path, folder);
  } catch (const overcoat::Error& e) {
    std::fprintf(stderr, "the painting replay made does not load: %s\n", e.what());
    std::abort();
  }
  return 0;
}
