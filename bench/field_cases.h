#pragma once
// Exact-field benchmark cases (issue 2, issue 8):
//   field.exact_query     signed query on the ~100k-triangle bumpy torus against CGAL's AABB
//                         tree and brute force (same torus, a subset of the points), one thread;
//                         .open_mesh: the winding-number path on the torus with a window cut;
//   field.sculpt_scaling  query time at 10,000 sculpt strokes over the time at none.

#include "bench_result.h"

namespace overcoat::bench {

BenchResults fieldExactQueryCase(const BenchOptions& options);
BenchResults fieldSculptScalingCase(const BenchOptions& options);

}  // namespace overcoat::bench
