#include "cli/script_source.h"

#include <filesystem>

#include "util/json_reader.h"
#include "paint/painting.h"
#include "util/error.h"

namespace overcoat::cli {

InputScript loadScriptOrPaintingInput(const std::string& path) {
  const nlohmann::json json = readJsonFile(path);
  if (!json.is_object() || !json.contains("format") || json["format"] != "overcoat-painting")
    return loadInputScript(path);
  const std::string folder = std::filesystem::path(path).parent_path().string();
  Painting painting = parsePainting(json, path, folder.empty() ? "." : folder);
  for (std::size_t i = 0; i < painting.input.proxies.size(); ++i) {
    const ScriptProxy& p = painting.input.proxies[i];
    if (p.missing)
      throw IoError(path, "input.proxies[" + std::to_string(i) + "].file",
                    "mesh file '" + p.file + "' not found (looked for " + p.path + ")");
  }
  return painting.input;
}

}  // namespace overcoat::cli
