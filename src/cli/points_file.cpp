#include "cli/points_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "util/error.h"

namespace overcoat {

std::vector<Vec3> readPointsFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw IoError(path, "", "no such file");
  if (std::filesystem::is_directory(path, ec)) throw IoError(path, "", "is a directory, not a points file");
  std::ifstream in(path);
  if (!in) throw IoError(path, "", "cannot be opened for reading");

  std::vector<Vec3> points;
  std::string line;
  for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ls(line);
    Vec3 p;
    std::string rest;
    if (!(ls >> p.x() >> p.y() >> p.z()))
      throw FormatError(path, "line " + std::to_string(lineNo), "expected three numbers 'x y z'");
    if (ls >> rest) throw FormatError(path, "line " + std::to_string(lineNo), "unexpected text '" + rest + "' after x y z");
    if (!p.allFinite()) throw FormatError(path, "line " + std::to_string(lineNo), "coordinate is NaN or infinite");
    points.push_back(p);
  }
  if (in.bad()) throw IoError(path, "", "read error");
  return points;
}

}  // namespace overcoat
