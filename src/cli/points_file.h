#pragma once
// Reads a points file: one "x y z" per line (world units); blank lines and lines starting
// with '#' are skipped.

#include <string>
#include <vector>

#include "geometry/vec3.h"

namespace overcoat {

// Throws IoError (missing, a directory) or FormatError naming the line and the problem
// (not three numbers, NaN or infinite values, trailing text).
std::vector<Vec3> readPointsFile(const std::string& path);

}  // namespace overcoat
