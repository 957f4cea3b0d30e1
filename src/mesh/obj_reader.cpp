#include "mesh/obj_reader.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <string_view>

#include "util/error.h"

namespace overcoat {
namespace {

// Splits off the next whitespace-separated token of `line`.
std::string_view nextToken(std::string_view& line) {
  const auto start = line.find_first_not_of(" \t\r");
  if (start == std::string_view::npos) {
    line = {};
    return {};
  }
  line.remove_prefix(start);
  const auto end = line.find_first_of(" \t\r");
  const std::string_view token = line.substr(0, end);
  line.remove_prefix(end == std::string_view::npos ? line.size() : end);
  return token;
}

bool parseDouble(std::string_view token, double& value) {
  // from_chars takes no leading '+', which exporters write ("+1.5").
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && ptr == token.data() + token.size();
}

}  // namespace

TriangleMesh readObj(const std::string& path, std::size_t maxTriangles, std::vector<std::string>* warnings) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, "", "cannot be opened for reading");
  TriangleMesh mesh;
  std::string text;
  std::vector<std::uint32_t> corners;
  std::size_t dropped = 0, firstDropped = 0;  // records without a surface, and the first one's line
  for (std::size_t lineNo = 1; std::getline(in, text); ++lineNo) {
    // A trailing backslash continues the record on the next line.
    while (!text.empty() && text.back() == '\\') {
      std::string more;
      if (!std::getline(in, more)) break;
      text.pop_back();
      text += ' ' + more;
      ++lineNo;
    }
    std::string_view line(text);
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const std::string_view keyword = nextToken(line);
    const auto where = [&] { return "line " + std::to_string(lineNo); };
    if (keyword == "v") {
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        const std::string_view token = nextToken(line);
        if (!parseDouble(token, p[k]))
          throw FormatError(path, where(), "expected three numbers after 'v', found '" + std::string(token) + "'");
      }
      if (!p.allFinite()) throw FormatError(path, where(), "vertex coordinate is NaN or infinite");
      mesh.vertices.push_back(p);
      if (mesh.vertices.size() > 3 * maxTriangles + 3)
        throw FormatError(path, where(), "vertices exceed the limit of " + std::to_string(3 * maxTriangles + 3));
    } else if (keyword == "f") {
      corners.clear();
      for (std::string_view token = nextToken(line); !token.empty(); token = nextToken(line)) {
        const std::string_view first = token.substr(0, token.find('/'));
        long long index = 0;
        const auto [ptr, ec] = std::from_chars(first.data(), first.data() + first.size(), index);
        if (ec != std::errc() || ptr != first.data() + first.size())
          throw FormatError(path, where(), "face corner '" + std::string(token) + "' is not a vertex index");
        const long long count = static_cast<long long>(mesh.vertices.size());
        const long long resolved = index < 0 ? count + index : index - 1;  // OBJ is 1-based
        if (index == 0 || resolved < 0 || resolved >= count)
          throw FormatError(path, where(), "vertex index " + std::to_string(index) + " out of range (" +
                                               std::to_string(count) + " vertices so far)");
        corners.push_back(static_cast<std::uint32_t>(resolved));
      }
      if (corners.size() < 3) {
        if (dropped++ == 0) firstDropped = lineNo;
        continue;
      }
      for (std::size_t k = 1; k + 1 < corners.size(); ++k) mesh.triangles.push_back({corners[0], corners[k], corners[k + 1]});
      if (mesh.triangles.size() > maxTriangles)
        throw FormatError(path, where(), "triangles exceed the limit of " + std::to_string(maxTriangles));
    } else if (keyword == "l" || keyword == "p") {
      if (dropped++ == 0) firstDropped = lineNo;
    }
    // Everything else (vt, vn, o, g, s, usemtl, mtllib, ...) carries no surface.
  }
  if (in.bad()) throw IoError(path, "", "read error");
  if (dropped > 0 && warnings)
    warnings->push_back(path + ": " + std::to_string(dropped) +
                        " points, lines and faces of fewer than three corners carry no surface and were dropped "
                        "(the first at line " + std::to_string(firstDropped) + ")");
  return mesh;
}

}  // namespace overcoat
