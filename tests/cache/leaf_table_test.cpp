// The read-path hash table against std::unordered_map, through inserts and erases.

#include <catch2/catch.hpp>
#include <random>
#include <unordered_map>

#include "cache/leaf_table.h"

using namespace overcoat;

TEST_CASE("the leaf table agrees with std::unordered_map through inserts and erases", "[cache][leaf_table]") {
  LeafTable table;
  std::unordered_map<std::uint64_t, std::uint32_t> reference;
  std::mt19937_64 rng(7);
  static const float values[1] = {0.0f};
  static const std::uint64_t mask[8] = {};
  // Keys from a small range so that collisions, re-inserts and erase chains are common.
  for (int step = 0; step < 200000; ++step) {
    const std::uint64_t key = rng() % 5000;
    if (rng() % 3 == 0) {
      table.erase(key);
      reference.erase(key);
    } else {
      const auto slot = static_cast<std::uint32_t>(rng());
      table.insert(key, values, mask, slot);
      reference[key] = slot;
    }
    if (step % 1000 == 0) {
      REQUIRE(table.size() == reference.size());
      for (std::uint64_t k = 0; k < 5000; ++k) {
        const LeafTable::Entry* e = table.find(k);
        const auto r = reference.find(k);
        REQUIRE((e != nullptr) == (r != reference.end()));
        if (e) REQUIRE(e->slot == r->second);
      }
    }
  }
  CHECK(table.find(LeafTable::kEmpty - 1) == nullptr);
}
