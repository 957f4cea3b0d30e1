#pragma once
// A file name's extension as the importers compare it.

#include <cctype>
#include <filesystem>
#include <string>

namespace overcoat {

// The file's extension, lower case, with its dot (".ply"; "" for none).
inline std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace overcoat
