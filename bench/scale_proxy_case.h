#pragma once
// scale.two_million_triangles: a generated closed proxy of 2,000,000 triangles (a bumpy torus)
// imported, queried and painted on, each command in its own measured process, at the full
// size and a tenth of it so that growth can be judged; its distances checked against a brute
// force over every triangle.

#include "bench_result.h"

namespace overcoat::bench {

BenchResults scaleTwoMillionTrianglesCase(const BenchOptions& options);

}  // namespace overcoat::bench
