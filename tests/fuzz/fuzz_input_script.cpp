// libFuzzer target: input script load (paint/input_script.h) from a file, and the round
// trip of whatever loads: written back and read again, it must load the same.

#include <cstdint>
#include <cstdlib>

#include "fuzz_scratch.h"
#include "paint/input_script.h"
#include "util/json_reader.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const overcoat::fuzz::Scratch scratch("input", {"box.obj", "star.obj"});
  const std::string path = scratch.write("script.json", data, size);
  if (path.empty()) return 0;
  overcoat::InputScriptLimits limits;
  limits.maxActions = 64;  // the fuzzer's memory cap, not the product's
  limits.maxPointsPerAction = 4096;
  overcoat::InputScript script;
  try {
    script = overcoat::loadInputScript(path, limits);
  } catch (const overcoat::Error&) {
    return 0;  // a clear, typed refusal is a correct answer to a bad file
  }
  // What loaded must survive being written and read back.
  const nlohmann::json again = overcoat::inputScriptToJson(script, [](const overcoat::ScriptProxy& p) { return p.path; });
  try {
    const overcoat::InputScript reread =
        overcoat::parseInputScript(again, path, scratch.folder().string(), true, "", limits);
    if (reread.actions.size() != script.actions.size() || reread.proxies.size() != script.proxies.size() ||
        reread.cameras.size() != script.cameras.size())
      std::abort();
    if (overcoat::inputScriptToJson(reread, [](const overcoat::ScriptProxy& p) { return p.path; }) != again)
      std::abort();
  } catch (const overcoat::Error& e) {
    std::fprintf(stderr, "round trip refused: %s\n", e.what());
    std::abort();
  }
  return 0;
}
