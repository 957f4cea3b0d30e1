// libFuzzer target: painting load (paint/painting.h) from a file, JSON text or CBOR, whole or
// streamed, and the round trip of whatever loads: written back (as a document, and by
// savePainting as JSON text and as CBOR) and read again, it must load and write the same.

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
    // savePainting's writer, read back from its temporary file (never committed: a flush
    // to disk per run would be most of the target's time).
    for (const auto encoding : {overcoat::DocumentEncoding::Json, overcoat::DocumentEncoding::Cbor}) {
      overcoat::DurableFile saved((scratch.folder() / "saved").string());
      overcoat::writePainting(painting, folder, saved, encoding);
      if (overcoat::paintingToJson(overcoat::loadPainting(saved.tempPath()), folder) != again) std::abort();
    }
  } catch (const overcoat::Error& e) {
    std::fprintf(stderr, "round trip refused: %s\n", e.what());
    std::abort();
  }
  return 0;
}
