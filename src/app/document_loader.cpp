#include "app/document_loader.h"

#include "paint/input_script.h"
#include "util/json_reader.h"
#include "paint/script_replay.h"
#include "util/error.h"

namespace overcoat::app {

LoadedDocument loadAnyDocument(const std::string& path, const CanvasOptions& options) {
  const nlohmann::json json = readJsonFile(path);
  std::string format;
  if (json.is_object() && json.contains("format") && json["format"].is_string()) format = json["format"].get<std::string>();
  LoadedDocument loaded;
  if (format == "overcoat-painting") {
    loaded.document = loadDocument(path);
  } else if (format == "overcoat-input") {
    const InputScript script = loadInputScript(path);
    loaded.document = Document(replayInputScript(script, options).painting);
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
