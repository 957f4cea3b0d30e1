#pragma once
// A reader-writer lock split into shards, so that readers on different threads touch
// different cache lines: a reader locks only its own thread's shard, a writer locks them
// all. The cache's readers are many and short (one sample) and its writers rare (leaf
// insertion, eviction, invalidation), so slower writes buy uncontended reads: measured
// here, two threads sampling through one std::shared_mutex ran 2-3x slower per sample
// than one thread.
//
// A thread must not take a second lock on the same mutex while it holds one.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <shared_mutex>
#include <pthread.h>

#include <thread>

namespace overcoat {

class ShardedSharedMutex {
 public:
  static constexpr std::size_t kShards = 16;

  // The calling thread's shard, in [0, kShards). Thread ids are addresses with zero low
  // bits, hence the multiplicative mix.
  static std::size_t threadShard() {
    // pthread_self: std::hash of a std::thread::id runs a byte hash on every call.
    const auto id = static_cast<std::uint64_t>(pthread_self());
    return static_cast<std::size_t>((id * 0x9E3779B97F4A7C15ull) >> 60);
  }

  void lockShared(std::size_t shard) { shards_[shard].mutex.lock_shared(); }
  void unlockShared(std::size_t shard) { shards_[shard].mutex.unlock_shared(); }

  // Exclusive: every shard, always in the same order (BasicLockable, for std::unique_lock).
  void lock() {
    for (Shard& s : shards_) s.mutex.lock();
  }
  void unlock() {
    for (std::size_t i = kShards; i-- > 0;) shards_[i].mutex.unlock();
  }

 private:
  struct alignas(64) Shard {
    std::shared_mutex mutex;
  };
  std::array<Shard, kShards> shards_;
};

// Holds the calling thread's shard of `mutex` shared for its lifetime.
class ShardedSharedLock {
 public:
  explicit ShardedSharedLock(ShardedSharedMutex& mutex)
      : mutex_(mutex), shard_(ShardedSharedMutex::threadShard()) {
    mutex_.lockShared(shard_);
  }
  ~ShardedSharedLock() { mutex_.unlockShared(shard_); }
  ShardedSharedLock(const ShardedSharedLock&) = delete;
  ShardedSharedLock& operator=(const ShardedSharedLock&) = delete;

  std::size_t shard() const { return shard_; }

 private:
  ShardedSharedMutex& mutex_;
  std::size_t shard_;
};

}  // namespace overcoat
