#pragma once
// Fills a cache's bands ahead of need on a thread of its own at low priority (nice 10): a
// flood over the band's leaves, one leaf at a time, from seeds on the proxy at each active
// level, until the bands are full or three quarters of the memory cap is used. Answers never
// depend on it (a voxel holds the same integers whoever fills it and whenever, and a ray walk
// finds the same root whichever cells are filled: docs/cache.md). Not a public header: FieldCache
// owns it (FieldCache::startPrefill) and nothing outside src/cache includes it.
//
// While a pause is held the worker touches nothing: the owner of the exact field edits its
// sculpts only under one. On a stale cache (sculpts changed) it waits for the painting's
// next query to bring it up to date. It takes proxy samples without any lock and holds the
// cache's locks only to decide, allocate and store a leaf.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <vector>

#include "cache/field_cache.h"

namespace overcoat {

class BandPrefill {
 public:
  explicit BandPrefill(FieldCache::Impl& cache);  // starts the worker
  ~BandPrefill();                                  // stops it (within a leaf's row) and joins
  BandPrefill(const BandPrefill&) = delete;
  BandPrefill& operator=(const BandPrefill&) = delete;

  // Returns once the worker is between steps; it stays there until every pause is resumed.
  void pause();
  void resume();
  // The band decisions changed (levels added or removed): seed the new levels and look
  // again at the leaves found outside before.
  void levelsChanged();

  std::uint64_t leavesFilled() const { return leavesFilled_.load(std::memory_order_relaxed); }
  double seconds() const { return double(nanos_.load(std::memory_order_relaxed)) * 1e-9; }
  bool idle() const;  // nothing queued: the bands it can reach are full (or the cap is near)

 private:
  enum class Visit : std::uint8_t { Queued, Inside, Outside };
  enum class Step { Inside, Outside, Interrupted, Later };

  void run();
  // Worker, lock not held: the next batch of seeds into keys (Inside: the last batch).
  Step seedBatch(std::vector<std::uint64_t>& keys);
  Step fillLeaf(std::uint64_t leafKey);  // worker, lock not held
  void enqueue(std::uint64_t leafKey);   // lock held

  FieldCache::Impl& cache_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::uint64_t> queue_;                  // leaf keys to visit, in flood order
  std::unordered_map<std::uint64_t, Visit> visited_;
  bool stop_ = false;
  bool reseed_ = true;   // seed again from the first triangle, for the levels active now
  bool seeding_ = false; // seed batches remain
  std::size_t seedCursor_ = 0;  // the next triangle to seed from (worker only)
  bool busy_ = false;   // the worker is in a step
  int pauses_ = 0;
  std::atomic<bool> interrupt_{false};  // a pause or stop is waiting: leave the leaf
  std::atomic<std::uint64_t> leavesFilled_{0}, nanos_{0};
  std::thread worker_;
};

}  // namespace overcoat
