#pragma once
// A reader-writer lock split into shards, so that readers on different threads touch
// different cache lines: a reader locks only its own thread's shard, a writer locks them
// all. The cache's readers are many and short (one sample) and its writers rare (leaf
// insertion, eviction, invalidation), so slower writes buy uncontended reads: measured
// here, two threads sampling through one std::shared_mutex ran 2-3x slower per sample
// than one thread.
//
// A thread must not take a second lock on the same mutex while it holds one: writers come
// first, so a second shared lock would wait for a writer that waits for the first. Nothing
// in the cache runs TBB work or another cache query under its lock (docs/cache.md).

#include <array>
#include <atomic>
#include <mutex>
#include <cstddef>
#include <cstdint>
#include <functional>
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

  // A reader counts itself in its shard, then looks for a writer; a writer raises its flag,
  // then waits for every shard's count to drain. Both sides are sequentially consistent, so
  // at least one of them sees the other (the Dekker pattern). An uncontended read costs two
  // atomic adds on the reader's own cache line: measured here, a third of a sample's time
  // went to std::shared_mutex's calls before.
  void lockShared(std::size_t shard) {
    Shard& s = shards_[shard];
    for (;;) {
      s.readers.fetch_add(1, std::memory_order_seq_cst);
      if (writer_.load(std::memory_order_seq_cst) == 0) return;
      releaseShared(s);
      writer_.wait(1, std::memory_order_acquire);
    }
  }
  void unlockShared(std::size_t shard) { releaseShared(shards_[shard]); }

  // Exclusive: one writer at a time (BasicLockable, for std::unique_lock).
  void lock() {
    writers_.lock();
    writer_.store(1, std::memory_order_seq_cst);
    for (Shard& s : shards_)
      for (int n = s.readers.load(std::memory_order_seq_cst); n != 0; n = s.readers.load(std::memory_order_seq_cst))
        s.readers.wait(n, std::memory_order_acquire);
  }
  void unlock() {
    writer_.store(0, std::memory_order_seq_cst);
    writer_.notify_all();
    writers_.unlock();
  }

 private:
  struct alignas(64) Shard {
    std::atomic<int> readers{0};
  };
  void releaseShared(Shard& s) {
    // The last reader out wakes a writer waiting for the shard to drain.
    if (s.readers.fetch_sub(1, std::memory_order_seq_cst) == 1 && writer_.load(std::memory_order_seq_cst) != 0)
      s.readers.notify_all();
  }
  std::array<Shard, kShards> shards_;
  alignas(64) std::atomic<int> writer_{0};
  std::mutex writers_;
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
