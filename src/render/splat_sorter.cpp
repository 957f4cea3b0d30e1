#include "render/splat_sorter.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <numeric>

namespace overcoat {

const char* splatSortAlgorithmName(SplatSortAlgorithm algorithm) {
  switch (algorithm) {
    case SplatSortAlgorithm::StdSort: return "std_sort";
    case SplatSortAlgorithm::TbbParallelSort: return "tbb_parallel_sort";
    default: return "parallel_radix";
  }
}

namespace {

// An unsigned integer whose ascending order is the float's descending order (farthest
// first). IEEE floats order like sign-magnitude integers: flip all bits of negatives and
// the sign bit of positives to get ascending order, then invert for descending.
std::uint32_t descendingBits(float key) {
  if (key == 0.0f) key = 0.0f;  // -0 and +0 compare equal, so they must map alike
  const std::uint32_t u = std::bit_cast<std::uint32_t>(key);
  const std::uint32_t ascending = (u & 0x80000000u) ? ~u : (u | 0x80000000u);
  return ~ascending;
}

// (key bits << 32 | index): ordering these integers is ordering by key, then index.
std::uint64_t record(const std::vector<float>& keys, std::size_t i) {
  return (static_cast<std::uint64_t>(descendingBits(keys[i])) << 32) | static_cast<std::uint32_t>(i);
}

std::vector<std::uint64_t> records(const std::vector<float>& keys, bool parallel) {
  std::vector<std::uint64_t> r(keys.size());
  if (!parallel) {
    for (std::size_t i = 0; i < keys.size(); ++i) r[i] = record(keys, i);
    return r;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, keys.size(), 1 << 14), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) r[i] = record(keys, i);
  });
  return r;
}

std::vector<std::uint32_t> indicesOf(const std::vector<std::uint64_t>& r) {
  std::vector<std::uint32_t> order(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) order[i] = static_cast<std::uint32_t>(r[i]);
  return order;
}

// Parallel LSD radix sort of (key, index) pairs on the 32 key bits, 8 bits a pass. Stable,
// and the input is in index order, so equal keys stay in index order. A pass whose digit
// is the same for every key (the high exponent bits of depths in one range, often) is
// skipped. Chunks count their digits in parallel, then scatter in parallel to offsets from
// one exclusive scan over (digit, chunk).
std::vector<std::uint32_t> radixOrder(const std::vector<float>& depthKeys) {
  const std::size_t n = depthKeys.size();
  std::vector<std::uint32_t> keys(n), keysTmp(n), index(n), indexTmp(n);
  constexpr std::size_t kChunk = 1 << 15;
  const std::size_t chunks = std::max<std::size_t>(1, (n + kChunk - 1) / kChunk);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    for (std::size_t i = c * kChunk, e = std::min(n, (c + 1) * kChunk); i < e; ++i) {
      keys[i] = descendingBits(depthKeys[i]);
      index[i] = static_cast<std::uint32_t>(i);
    }
  });
  std::vector<std::array<std::size_t, 256>> counts(chunks);
  for (int shift = 0; shift < 32; shift += 8) {
    tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
      auto& h = counts[c];
      h.fill(0);
      for (std::size_t i = c * kChunk, e = std::min(n, (c + 1) * kChunk); i < e; ++i) ++h[(keys[i] >> shift) & 0xFF];
    });
    std::size_t nonEmptyDigits = 0;
    for (int d = 0; d < 256; ++d) {
      std::size_t total = 0;
      for (std::size_t c = 0; c < chunks; ++c) total += counts[c][d];
      nonEmptyDigits += total > 0;
    }
    if (nonEmptyDigits <= 1) continue;  // every key has this digit: the pass would not move anything
    std::size_t running = 0;
    for (int d = 0; d < 256; ++d)
      for (std::size_t c = 0; c < chunks; ++c) {
        const std::size_t count = counts[c][d];
        counts[c][d] = running;
        running += count;
      }
    tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
      auto& offset = counts[c];
      for (std::size_t i = c * kChunk, e = std::min(n, (c + 1) * kChunk); i < e; ++i) {
        const std::size_t at = offset[(keys[i] >> shift) & 0xFF]++;
        keysTmp[at] = keys[i];
        indexTmp[at] = index[i];
      }
    });
    keys.swap(keysTmp);
    index.swap(indexTmp);
  }
  return index;
}

}  // namespace

std::vector<std::uint32_t> backToFrontOrder(const std::vector<float>& depthKeys, SplatSortAlgorithm algorithm) {
  switch (algorithm) {
    case SplatSortAlgorithm::StdSort: {
      std::vector<std::uint64_t> r = records(depthKeys, false);
      std::sort(r.begin(), r.end());
      return indicesOf(r);
    }
    case SplatSortAlgorithm::TbbParallelSort: {
      std::vector<std::uint64_t> r = records(depthKeys, true);
      tbb::parallel_sort(r.begin(), r.end());
      return indicesOf(r);
    }
    default: return radixOrder(depthKeys);
  }
}

std::vector<std::uint32_t> backToFrontOrderReference(const std::vector<float>& depthKeys) {
  std::vector<std::uint32_t> order(depthKeys.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return depthKeys[a] > depthKeys[b]; });
  return order;
}

}  // namespace overcoat
