#include <catch2/catch.hpp>
#include <random>

#include "render/splat_sorter.h"

using namespace overcoat;

namespace {

// Keys as a painting produces them, plus the awkward cases: many exact ties, negative
// depths (behind the painting camera's target plane, an orthographic view), +0 and -0.
std::vector<float> awkwardKeys(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> depth(-3.0f, 12.0f);
  std::vector<float> keys(n);
  for (std::size_t i = 0; i < n; ++i) {
    switch (rng() % 8) {
      case 0: keys[i] = 1.5f; break;                                  // ties
      case 1: keys[i] = (rng() & 1) ? 0.0f : -0.0f; break;           // signed zeros
      case 2: keys[i] = -depth(rng); break;                            // negatives
      case 3: keys[i] = 1e-30f * static_cast<float>(rng() % 5); break;  // tiny, denormal-ish
      default: keys[i] = depth(rng); break;
    }
  }
  return keys;
}

}  // namespace

TEST_CASE("Every splat sort gives the brute-force back-to-front order, ties in index order", "[render][sort]") {
  for (std::size_t n : {0, 1, 2, 17, 1000, 70000, 300000}) {
    const std::vector<float> keys = awkwardKeys(n, static_cast<std::uint32_t>(n) + 7);
    const std::vector<std::uint32_t> reference = backToFrontOrderReference(keys);
    for (SplatSortAlgorithm a : {SplatSortAlgorithm::StdSort, SplatSortAlgorithm::TbbParallelSort,
                                 SplatSortAlgorithm::ParallelRadix}) {
      INFO(splatSortAlgorithmName(a) << " on " << n << " keys");
      const std::vector<std::uint32_t> order = backToFrontOrder(keys, a);
      REQUIRE(order.size() == n);
      CHECK(order == reference);
    }
  }
}

TEST_CASE("The reference order is farthest first", "[render][sort]") {
  const std::vector<float> keys = {2.0f, 5.0f, -1.0f, 5.0f, 3.0f};
  CHECK(backToFrontOrderReference(keys) == std::vector<std::uint32_t>{1, 3, 4, 0, 2});
  CHECK(backToFrontOrder(keys) == std::vector<std::uint32_t>{1, 3, 4, 0, 2});
}
