// LeafStore, the cache's table of leaves, against a std::unordered_map doing the same.

#include <algorithm>
#include <chrono>
#include <thread>
#include <catch2/catch.hpp>
#include <random>
#include <set>
#include <unordered_map>

#include "cache/leaf_store.h"

using namespace overcoat;

namespace {

// Keys of leaves in a small cube of leaf indices (negative ones too), so that inserts and
// erases keep hitting the same keys and the table's probe chains collide.
std::uint64_t randomKey(std::mt19937_64& rng, int span) {
  std::uniform_int_distribution<int> c(-span, span);
  return packKey(c(rng), c(rng), c(rng));
}

void checkSame(const LeafStore& store, const std::unordered_map<std::uint64_t, CacheLeaf*>& model) {
  REQUIRE(store.size() == model.size());
  std::size_t visited = 0;
  store.forEach([&](std::uint64_t key, CacheLeaf& leaf) {
    ++visited;
    const auto it = model.find(key);
    REQUIRE(it != model.end());
    CHECK(it->second == &leaf);
  });
  CHECK(visited == model.size());
  for (const auto& [key, leaf] : model) REQUIRE(store.find(key) == leaf);
}

}  // namespace

TEST_CASE("LeafStore insert, find and erase agree with an unordered_map", "[cache][leafstore]") {
  const std::size_t poolLeaves = GENERATE(std::size_t{0}, std::size_t{16});
  CAPTURE(poolLeaves);
  LeafStore store(poolLeaves);
  std::unordered_map<std::uint64_t, CacheLeaf*> model;
  std::set<std::uint64_t> serials;
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> op(0, 9);
  const int span = 6;  // 13^3 = 2197 possible keys
  for (int step = 0; step < 30000; ++step) {
    const std::uint64_t key = randomKey(rng, span);
    const int o = op(rng);
    if (o < 5) {
      CacheLeaf* leaf = store.insert(key);
      REQUIRE(leaf != nullptr);
      const auto it = model.find(key);
      if (it != model.end()) {
        REQUIRE(leaf == it->second);  // the existing leaf, not a new one
      } else {
        // A new, empty leaf at the key's origin, with a serial never seen before.
        for (int k = 0; k < 3; ++k) REQUIRE(leaf->origin[k] == unpackKeyAxis(key, k) * kLeafDim);
        REQUIRE(leaf->filledCount() == 0);
        REQUIRE(leaf->voxels != nullptr);
        REQUIRE(std::all_of(leaf->voxels, leaf->voxels + 512, [](const VoxelSample& v) {
          return v.value == 0 && v.gradient[0] == 0 && v.gradient[1] == 0 && v.gradient[2] == 0;
        }));
        REQUIRE(serials.insert(leaf->serial).second);
        // Its voxels are its own: write a marker the later checks read back.
        leaf->voxels[0].value = static_cast<std::int32_t>(key & 0x7fffffff);
        leaf->voxels[511].gradient[2] = static_cast<std::int32_t>(leaf->serial);
        model.emplace(key, leaf);
      }
    } else if (o < 8) {
      store.erase(key);
      model.erase(key);
      REQUIRE(store.find(key) == nullptr);
    } else {
      const auto it = model.find(key);
      REQUIRE(store.find(key) == (it == model.end() ? nullptr : it->second));
    }
    REQUIRE(store.size() == model.size());
    if (step % 2500 == 0) checkSame(store, model);
  }
  checkSame(store, model);
  // The leaves kept their voxels through every table growth and backward shift.
  for (const auto& [key, leaf] : model) {
    CHECK(leaf->voxels[0].value == static_cast<std::int32_t>(key & 0x7fffffff));
    CHECK(leaf->voxels[511].gradient[2] == static_cast<std::int32_t>(leaf->serial));
  }
  // Keys of far-apart leaves, at the ends of the 21-bit range.
  for (const std::uint64_t key : {packKey(-(1 << 19), 0, 0), packKey(0, (1 << 19) - 1, -(1 << 19)), packKey(-1, -1, -1)}) {
    CacheLeaf* leaf = store.insert(key);
    CHECK(store.find(key) == leaf);
    CHECK(leaf->origin[0] == unpackKeyAxis(key, 0) * kLeafDim);
    model.emplace(key, leaf);
  }
  checkSame(store, model);
  const std::size_t bytesBefore = store.memoryBytes();
  CHECK(bytesBefore >= model.size() * 512 * sizeof(VoxelSample));
  CHECK(LeafStore::bytesPerLeaf() >= 512 * sizeof(VoxelSample));
  store.clear();
  CHECK(store.size() == 0);
  for (const auto& entry : model) CHECK(store.find(entry.first) == nullptr);
  CHECK(store.memoryBytes() < bytesBefore);
}

TEST_CASE("LeafStore::evictTo drops the least recently stamped leaves and spares the protected stamp",
          "[cache][leafstore]") {
  std::mt19937_64 rng(11);
  for (int round = 0; round < 20; ++round) {
    LeafStore store;
    std::unordered_map<std::uint64_t, std::uint32_t> stamps;  // the model: key -> last use
    std::uniform_int_distribution<std::uint32_t> stamp(1, 60);  // repeats: ties are broken by key
    const int count = 50 + 20 * round;
    while (int(stamps.size()) < count) {
      const std::uint64_t key = randomKey(rng, 8);
      if (stamps.count(key)) continue;
      const std::uint32_t s = stamp(rng);
      store.insert(key)->lastUse.store(s);
      stamps.emplace(key, s);
    }
    const std::uint32_t protectedStamp = stamp(rng);
    const std::size_t target = std::uniform_int_distribution<std::size_t>(0, count + 5)(rng);

    // Brute force: every unprotected leaf by (stamp, key), the oldest dropped first.
    std::vector<std::pair<std::uint32_t, std::uint64_t>> order;
    for (const auto& [key, s] : stamps)
      if (s != protectedStamp) order.emplace_back(s, key);
    std::sort(order.begin(), order.end());
    std::unordered_map<std::uint64_t, CacheLeaf*> expected;
    store.forEach([&](std::uint64_t key, CacheLeaf& leaf) { expected.emplace(key, &leaf); });
    std::size_t expectedEvicted = 0;
    for (const auto& [s, key] : order) {
      if (expected.size() <= target) break;
      expected.erase(key);
      ++expectedEvicted;
    }

    const std::size_t evicted = store.evictTo(target, protectedStamp);
    INFO("round " << round << ": " << count << " leaves, target " << target << ", protected stamp " << protectedStamp);
    CHECK(evicted == expectedEvicted);
    checkSame(store, expected);
    // Unless only protected leaves are left, the target is met.
    if (store.size() > target)
      store.forEach([&](std::uint64_t, CacheLeaf& leaf) { CHECK(leaf.lastUse.load() == protectedStamp); });
    // Every leaf kept is at least as recent as every leaf dropped.
    std::uint32_t newestDropped = 0, oldestKept = ~0u;
    for (const auto& [key, s] : stamps) {
      if (s == protectedStamp) continue;
      if (expected.count(key)) oldestKept = std::min(oldestKept, s);
      else newestDropped = std::max(newestDropped, s);
    }
    if (evicted > 0 && oldestKept != ~0u) CHECK(newestDropped <= oldestKept);
    CHECK(store.evictTo(store.size(), protectedStamp) == 0);  // already there
  }
}

TEST_CASE("LeafStore's pool hands out leaves made ahead on its own thread, empty and apart", "[cache][leafstore]") {
  LeafStore store(16);
  CHECK(store.pooledLeaves() == 0);  // the thread starts with the first insert
  CacheLeaf* first = store.insert(packKey(0, 0, 0));
  first->voxels[3].value = 7;
  CHECK(store.leavesMadeOnDemand() == 1);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (store.pooledLeaves() < 16 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  REQUIRE(store.pooledLeaves() == 16);
  // Eight leaves now come from the pool: none is made on demand, each is empty and its own.
  std::set<VoxelSample*> buffers{first->voxels};
  for (int i = 1; i <= 8; ++i) {
    CacheLeaf* leaf = store.insert(packKey(i, -i, 2 * i));
    CHECK(leaf->origin[0] == i * kLeafDim);
    CHECK(leaf->origin[1] == -i * kLeafDim);
    CHECK(leaf->filledCount() == 0);
    CHECK(leaf->voxels[3].value == 0);
    CHECK(buffers.insert(leaf->voxels).second);
  }
  CHECK(store.leavesMadeOnDemand() == 1);
  CHECK(store.find(packKey(0, 0, 0))->voxels[3].value == 7);
  CHECK(store.size() == 9);
}
