#include "mesh/off_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "util/error.h"

namespace overcoat {
namespace {

// Yields the non-empty, comment-stripped lines of the file with their numbers.
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& path) : in_(in), path_(path) {}
  // Next content line into `out`; false at end of file.
  bool next(std::istringstream& out) {
    std::string line;
    while (std::getline(in_, line)) {
      ++number_;
      if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      out.clear();
      out.str(line);
      return true;
    }
    return false;
  }
  std::istringstream expect(const char* what) {
    std::istringstream s;
    if (!next(s)) throw FormatError(path_, "line " + std::to_string(number_), std::string("file ends before ") + what);
    return s;
  }
  std::string where() const { return "line " + std::to_string(number_); }

 private:
  std::istream& in_;
  const std::string& path_;
  std::size_t number_ = 0;
};

}  // namespace

TriangleMesh readOff(const std::string& path, std::size_t maxTriangles) {
  std::ifstream in(path);
  if (!in) throw IoError(path, "", "cannot be opened for reading");
  LineReader lines(in, path);

  std::istringstream header = lines.expect("the OFF header");
  std::string magic;
  header >> magic;
  if (magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0)
    throw FormatError(path, lines.where(), "expected an OFF header, found '" + magic + "'");
  long long nv = -1, nf = -1, ne = 0;
  if (!(header >> nv)) {  // counts may sit on their own line
    std::istringstream counts = lines.expect("the vertex and face counts");
    counts >> nv >> nf >> ne;
  } else {
    header >> nf >> ne;
  }
  if (nv < 0 || nf < 0) throw FormatError(path, lines.where(), "expected vertex and face counts");
  if (static_cast<unsigned long long>(nf) > maxTriangles)
    throw FormatError(path, lines.where(), std::to_string(nf) + " faces exceed the limit of " + std::to_string(maxTriangles));

  TriangleMesh mesh;
  if (static_cast<unsigned long long>(nv) > 3ull * maxTriangles + 3)
    throw FormatError(path, lines.where(), std::to_string(nv) + " vertices exceed the limit of " + std::to_string(3 * maxTriangles + 3));
  // A header can lie: reserve no more than a small file could hold.
  mesh.vertices.reserve(static_cast<std::size_t>(std::min<long long>(nv, 1 << 16)));
  for (long long v = 0; v < nv; ++v) {
    std::istringstream s = lines.expect("all vertices are read");
    Vec3 p;
    if (!(s >> p.x() >> p.y() >> p.z())) throw FormatError(path, lines.where(), "expected three vertex coordinates");
    if (!p.allFinite()) throw FormatError(path, lines.where(), "coordinate is NaN or infinite");
    mesh.vertices.push_back(p);
  }
  for (long long f = 0; f < nf; ++f) {
    std::istringstream s = lines.expect("all faces are read");
    long long n = 0;
    if (!(s >> n) || n < 1) throw FormatError(path, lines.where(), "expected a face's corner count");
    std::vector<std::uint32_t> corners;
    for (long long k = 0; k < n; ++k) {
      long long index;
      if (!(s >> index)) throw FormatError(path, lines.where(), "face has fewer indices than its count says");
      if (index < 0 || index >= nv)
        throw FormatError(path, lines.where(), "vertex index " + std::to_string(index) + " out of range 0.." + std::to_string(nv - 1));
      corners.push_back(static_cast<std::uint32_t>(index));
    }
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) mesh.triangles.push_back({corners[0], corners[k], corners[k + 1]});
    if (mesh.triangles.size() > maxTriangles)
      throw FormatError(path, lines.where(), "triangles exceed the limit of " + std::to_string(maxTriangles));
  }
  return mesh;
}

}  // namespace overcoat
