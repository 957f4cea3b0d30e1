#pragma once
// The cache's leaves: 8^3 voxels each, the voxel samples held in an OpenVDB tree's leaf
// buffers (values and gradients as Vec4i), with per-leaf bookkeeping beside them: which
// voxels are filled, which cells passed the feature test, and the LRU stamp. A leaf is
// allocated empty and its voxels are filled one by one as queries need them.
//
// Not thread-safe by itself: the cache reads and fills voxels under its shared lock and
// inserts, evicts and rewrites under its exclusive lock. Voxel fills under the shared lock
// are race-free: a voxel's sample is written before its filled bit is set (release) and
// read only after the bit is seen (acquire); two threads filling one voxel write the same
// integers.

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "cache/cell_interpolant.h"
#include "cache/voxel_lattice.h"

namespace overcoat {

struct CacheLeaf {
  // The read path's fast lane first, on one cache line: a cell marked ready has its corners
  // filled and interpolates (a warm query reads this and the corner samples only).
  VoxelSample* voxels = nullptr;   // 512 samples, voxel (i,j,k) at voxelOffsetInLeaf
  std::array<std::atomic<std::uint64_t>, 7> readyLow{};   // cells 0..447 ready (see ready())
  std::atomic<std::uint64_t> readyHigh{0};                // cells 448..511
  std::atomic<std::uint32_t> lastUse{0};                  // LRU stamp
  // Whether queries whose cell's lower corner lies here are served from the grid: decided
  // for the active levels and the current sculpts (BandClassifier), undecided for a leaf
  // allocated only for the corners of its neighbours' cells. A cell is ready only in a leaf
  // inside a band, so the answer to a query never depends on what was asked before.
  enum Band : std::uint8_t { kUndecided = 0, kInside = 1, kOutside = 2 };
  std::atomic<std::uint8_t> band{kUndecided};
  int origin[3] = {0, 0, 0};       // index of the first voxel (multiples of 8)
  std::array<std::uint32_t, kLeafVoxels> proxyNormals{};  // packUnitVector(grad f_P), filled voxels
  std::array<std::atomic<std::uint64_t>, 8> claimed{};    // voxel being filled (or filled)
  std::array<std::atomic<std::uint64_t>, 8> filled{};     // voxel filled bits
  std::array<std::atomic<std::uint64_t>, 8> tested{};     // cell (by lower corner) feature-tested
  std::array<std::atomic<std::uint64_t>, 8> smooth{};     // cell passed the feature test
  double narrowLipschitz = 0.0;    // sum of |K| 3/(2R) over the kernels the grid cannot hold
                                   // (SculptGrid) that reach the leaf's cells; 0: none
  double sculptBound = 0.0;        // world units: |sum of all kernels| stays below it over the
                                   // leaf's cells (SculptGrid::regionBound)
  // The grid kernels whose support meets the leaf's cells, each as its stroke number, a count
  // and the numbers of its segments that reach the leaf: [id, n, seg_1 .. seg_n, id, ...].
  std::vector<std::uint32_t> gridKernels;
  std::uint64_t serial = 0;        // unique per allocation

  bool ready(int offset) const {
    const std::atomic<std::uint64_t>& w = offset < 448 ? readyLow[offset >> 6] : readyHigh;
    return (w.load(std::memory_order_acquire) >> (offset & 63)) & 1u;
  }
  // Decisions changed (levels, sculpts nearby): no cell is ready, the band is undecided.
  void forgetBand() {
    for (auto& w : readyLow) w.store(0, std::memory_order_relaxed);
    readyHigh.store(0, std::memory_order_relaxed);
    band.store(kUndecided, std::memory_order_relaxed);
  }
  void setReady(int offset) {
    std::atomic<std::uint64_t>& w = offset < 448 ? readyLow[offset >> 6] : readyHigh;
    w.fetch_or(std::uint64_t(1) << (offset & 63), std::memory_order_release);
  }
  static bool bit(const std::array<std::atomic<std::uint64_t>, 8>& bits, int offset) {
    return (bits[offset >> 6].load(std::memory_order_acquire) >> (offset & 63)) & 1u;
  }
  static void setBit(std::array<std::atomic<std::uint64_t>, 8>& bits, int offset) {
    bits[offset >> 6].fetch_or(std::uint64_t(1) << (offset & 63), std::memory_order_release);
  }
  int filledCount() const;
};

class LeafStore {
 public:
  // poolLeaves: empty leaves kept made ahead of need by a thread of the store's own (started
  // by the first insert), so a query does not pay the first touch of their memory; 0: none.
  explicit LeafStore(std::size_t poolLeaves = 0);
  ~LeafStore();
  LeafStore(const LeafStore&) = delete;
  LeafStore& operator=(const LeafStore&) = delete;

  // The leaf of `key`, or nullptr. One multiply and usually one probe.
  CacheLeaf* find(std::uint64_t key) const {
    const std::size_t mask = table_.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      const Slot& s = table_[i];
      if (s.key == key) return s.leaf;
      if (s.key == kEmpty) return nullptr;
    }
  }
  // Allocates the (empty) leaf of `key`; returns the existing one if present.
  CacheLeaf* insert(std::uint64_t key);
  // Drops the leaf of `key` (its filled voxels are lost).
  void erase(std::uint64_t key);
  void clear();

  std::size_t size() const { return size_; }
  // Every leaf, in no particular order.
  void forEach(const std::function<void(std::uint64_t key, CacheLeaf&)>& visit) const;
  // Every leaf whose cells' region meets boxWorld (world units, on `lattice`).
  void forEachMeeting(const VoxelLattice& lattice, const Aabb& boxWorld, const std::function<void(CacheLeaf&)>& visit) const;
  // Evicts least recently used leaves not stamped `protectedStamp` until at most `target`
  // leaves remain. Returns how many it evicted.
  std::size_t evictTo(std::size_t target, std::uint32_t protectedStamp);

  // Bytes: the OpenVDB tree (leaf buffers and internal nodes), the bookkeeping and the table.
  // Not the pooled leaves, whose number follows thread timing (at most the pool's size).
  std::size_t memoryBytes() const;
  // Empty leaves waiting in the pool, and the leaves insert had to make itself.
  std::size_t pooledLeaves() const;
  std::size_t leavesMadeOnDemand() const;
  // Bytes one more leaf costs.
  static std::size_t bytesPerLeaf();

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);  // never a packed key
  struct Slot {
    std::uint64_t key = kEmpty;
    CacheLeaf* leaf = nullptr;
  };
  static std::size_t hash(std::uint64_t key) { return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32); }
  void tableInsert(std::uint64_t key, CacheLeaf* leaf);
  void tableErase(std::uint64_t key);

  struct Tree;
  std::unique_ptr<Tree> tree_;
  std::vector<Slot> table_;  // open addressing, power-of-two size, at most half full
  std::size_t size_ = 0;
  std::uint64_t nextSerial_ = 1;
};

}  // namespace overcoat
