#include "cli/script_source.h"


#include "util/streamed_json.h"
#include "paint/painting.h"
#include "util/error.h"

namespace overcoat::cli {

InputScript loadScriptOrPaintingInput(const std::string& path) {
  if (jsonFileFormat(path) != "overcoat-painting") return loadInputScript(path);
  Painting painting = loadPainting(path);
  for (std::size_t i = 0; i < painting.input.proxies.size(); ++i) {
    const ScriptProxy& p = painting.input.proxies[i];
    if (p.missing)
      throw IoError(path, "input.proxies[" + std::to_string(i) + "].file",
                    "mesh file '" + p.file + "' not found (looked for " + p.path + ")");
  }
  return painting.input;
}

}  // namespace overcoat::cli
