#pragma once
// The cache's read-path index: an open-addressing hash map from a leaf key to the leaf's
// 512 values, cell mask and bookkeeping slot. One multiply and usually one probe, where a lookup
// through OpenVDB's tree walks the root's std::map and two internal nodes (measured about
// 20 ns slower per sample here). The OpenVDB tree still owns the values; this only points
// into its leaf buffers. Not thread-safe by itself: the cache reads it under its shared
// lock and changes it under its exclusive lock.

#include <cstdint>
#include <vector>

namespace overcoat {

class LeafTable {
 public:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);  // never a packed leaf key

  struct Entry {
    std::uint64_t key = kEmpty;
    const float* values = nullptr;           // the leaf's buffer, 512 floats
    const std::uint64_t* cellMask = nullptr; // 512 bits: cell at voxel offset o interpolates
    std::uint32_t slot = 0;                  // the cache's bookkeeping record
  };

  LeafTable() { entries_.resize(64); }

  // The entry for `key`, or nullptr.
  const Entry* find(std::uint64_t key) const {
    const std::size_t mask = entries_.size() - 1;
    for (std::size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      const Entry& e = entries_[i];
      if (e.key == key) return &e;
      if (e.key == kEmpty) return nullptr;
    }
  }

  // Adds or replaces the entry for `key`.
  void insert(std::uint64_t key, const float* values, const std::uint64_t* cellMask, std::uint32_t slot) {
    if (2 * (size_ + 1) > entries_.size()) grow();
    const std::size_t mask = entries_.size() - 1;
    std::size_t i = hash(key) & mask;
    while (entries_[i].key != kEmpty && entries_[i].key != key) i = (i + 1) & mask;
    if (entries_[i].key == kEmpty) ++size_;
    entries_[i] = {key, values, cellMask, slot};
  }

  // Removes `key` if present (backward-shift deletion keeps every probe chain intact).
  void erase(std::uint64_t key) {
    const std::size_t mask = entries_.size() - 1;
    std::size_t i = hash(key) & mask;
    while (entries_[i].key != key) {
      if (entries_[i].key == kEmpty) return;
      i = (i + 1) & mask;
    }
    for (std::size_t j = (i + 1) & mask;; j = (j + 1) & mask) {
      if (entries_[j].key == kEmpty) break;
      // Entry j may move into the hole at i unless its home lies cyclically in (i, j].
      const std::size_t home = hash(entries_[j].key) & mask;
      if (((j - home) & mask) >= ((j - i) & mask)) {
        entries_[i] = entries_[j];
        i = j;
      }
    }
    entries_[i] = Entry{};
    --size_;
  }

  std::size_t size() const { return size_; }
  std::size_t memoryBytes() const { return entries_.capacity() * sizeof(Entry); }

 private:
  static std::size_t hash(std::uint64_t key) { return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32); }

  void grow() {
    std::vector<Entry> old(entries_.size() * 2);
    old.swap(entries_);
    size_ = 0;
    for (const Entry& e : old)
      if (e.key != kEmpty) insert(e.key, e.values, e.cellMask, e.slot);
  }

  std::vector<Entry> entries_;  // size is a power of two, at most half full
  std::size_t size_ = 0;
};

}  // namespace overcoat
