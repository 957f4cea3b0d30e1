// libFuzzer target: painting load (paint/painting.h) from a file, and the round trip of
// whatever loads: written back and read again, it must load and write the same.

#include <cstdint>
#include <cstdlib>

#include "fuzz_scratch.h"
#include "paint/painting.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const overcoat::fuzz::Scratch scratch("painting");
  const std::string path = scratch.write("painting.json", data, size);
  if (path.empty()) return 0;
  overcoat::Painting painting;
  try {
    painting = overcoat::loadPainting(path);
  } catch (const overcoat::Error&) {
    return 0;  // a clear, typed refusal is a correct answer to a bad file
  }
  const std::string folder = scratch.folder().string();
  const nlohmann::json again = overcoat::paintingToJson(painting, folder);
  try {
    const overcoat::Painting reread = overcoat::parsePainting(again, path, folder);
    if (reread.strokes.size() != painting.strokes.size() || reread.sculpts.size() != painting.sculpts.size())
      std::abort();
    if (overcoat::paintingToJson(reread, folder) != again) std::abort();
  } catch (const overcoat::Error& e) {
    std::fprintf(stderr, "round trip refused: %s\n", e.what());
    std::abort();
  }
  return 0;
}
