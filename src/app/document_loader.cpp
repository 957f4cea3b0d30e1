#include "app/document_loader.h"

#include "paint/input_script.h"
#include "util/streamed_json.h"
#include "paint/script_replay.h"
#include "util/error.h"

namespace overcoat::app {

LoadedDocument loadAnyDocument(const std::string& path, const CanvasOptions& options, Interrupter* interrupter) {
  // Only as far as the format: a painting is then read once, a stroke at a time.
  const std::string format = jsonFileFormat(path);
  LoadedDocument loaded;
  if (format == "overcoat-painting") {
    loaded.document = loadDocument(path, interrupter);
  } else if (format == "overcoat-input") {
    const InputScript script = loadInputScript(path);
    loaded.document = Document(replayInputScript(script, options, interrupter).painting);
    // A new painting: Save must not write it over the script it was replayed from.
    loaded.document.setPath("");
    loaded.fromInputScript = true;
  } else {
    throw FormatError(path, "format", format.empty() ? "missing: expected \"overcoat-painting\" or \"overcoat-input\""
                                                     : "is \"" + format + "\", expected \"overcoat-painting\" or \"overcoat-input\"");
  }
  return loaded;
}

}  // namespace overcoat::app
