#pragma once
// Back-to-front order of splats by their eq. 10 depth keys (paper 3.5): every splat of the
// painting, across strokes, farthest first, so the over operator composites correctly.
// Ties keep the lower index first (stroke order), so the order is deterministic.

#include <cstdint>
#include <vector>

namespace overcoat {

enum class SplatSortAlgorithm {
  StdSort,          // std::sort on (key, index) records, one thread: the reference
  TbbParallelSort,  // tbb::parallel_sort on the same records
  ParallelRadix,    // LSD radix sort on the float keys' bits, passes parallel with TBB
};

// "std_sort", "tbb_parallel_sort", "parallel_radix".
const char* splatSortAlgorithmName(SplatSortAlgorithm algorithm);

// The default: the fastest measured on the bench (bench/render_bench.cpp, docs/rendering.md).
inline constexpr SplatSortAlgorithm kDefaultSplatSort = SplatSortAlgorithm::ParallelRadix;

// Indices of `depthKeys` (world units, larger is farther; must not be NaN) from the
// farthest to the nearest; equal keys in increasing index order.
std::vector<std::uint32_t> backToFrontOrder(const std::vector<float>& depthKeys,
                                            SplatSortAlgorithm algorithm = kDefaultSplatSort);

// The same order by brute force: std::stable_sort on the float keys themselves with a
// plain comparison. The reference the tests check every algorithm against.
std::vector<std::uint32_t> backToFrontOrderReference(const std::vector<float>& depthKeys);

}  // namespace overcoat
