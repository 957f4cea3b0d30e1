#include "cache/band_prefill.h"

#include <chrono>

#include "cache/background_priority.h"
#include "cache/field_cache_impl.h"

namespace overcoat {
namespace {

// Seeds per level: triangle centroids, every n-th, moved along the proxy's gradient; taken
// a batch per step, so a pause waits for one batch at most.
constexpr std::size_t kSeedsPerLevel = 4096;
constexpr std::size_t kSeedBatch = 64;


}  // namespace

BandPrefill::BandPrefill(FieldCache::Impl& cache) : cache_(cache), worker_([this] { run(); }) {}

BandPrefill::~BandPrefill() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    interrupt_.store(true, std::memory_order_relaxed);
  }
  changed_.notify_all();
  worker_.join();
}

void BandPrefill::pause() {
  std::unique_lock<std::mutex> lock(mutex_);
  ++pauses_;
  interrupt_.store(true, std::memory_order_relaxed);
  changed_.wait(lock, [this] { return !busy_; });
}

void BandPrefill::resume() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (--pauses_ == 0) interrupt_.store(stop_, std::memory_order_relaxed);
  }
  changed_.notify_all();
}

void BandPrefill::levelsChanged() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    reseed_ = true;
    for (auto& [key, visit] : visited_)
      if (visit == Visit::Outside) {
        visit = Visit::Queued;
        queue_.push_back(key);
      }
  }
  changed_.notify_all();
}

bool BandPrefill::idle() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.empty() && !reseed_ && !seeding_ && !busy_;
}

void BandPrefill::enqueue(std::uint64_t key) {
  if (visited_.emplace(key, Visit::Queued).second) queue_.push_back(key);
}

void BandPrefill::run() {
  lowerThisThreadsPriority();
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stop_ || (pauses_ == 0 && (reseed_ || seeding_ || !queue_.empty())); });
    if (stop_) return;
    if (reseed_) {  // from the first triangle, for the levels active now
      reseed_ = false;
      seeding_ = true;
      seedCursor_ = 0;
    }
    busy_ = true;
    const bool seed = seeding_;
    const std::uint64_t key = seed ? 0 : queue_.front();
    if (!seed) queue_.pop_front();
    lock.unlock();

    const auto start = std::chrono::steady_clock::now();
    std::vector<std::uint64_t> seeds;
    const Step step = seed ? seedBatch(seeds) : fillLeaf(key);
    nanos_.fetch_add(static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                    std::chrono::steady_clock::now() - start)
                                                    .count()),
                     std::memory_order_relaxed);

    lock.lock();
    busy_ = false;
    if (seed) {
      for (const std::uint64_t k : seeds) enqueue(k);
      if (step == Step::Inside) seeding_ = false;  // every triangle seeded
    } else {
      switch (step) {
        case Step::Interrupted:
        case Step::Later:
          queue_.push_front(key);
          break;
        case Step::Outside:
          visited_[key] = Visit::Outside;
          break;
        case Step::Inside: {
          visited_[key] = Visit::Inside;
          leavesFilled_.fetch_add(1, std::memory_order_relaxed);
          const int x = unpackKeyAxis(key, 0), y = unpackKeyAxis(key, 1), z = unpackKeyAxis(key, 2);
          for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dz = -1; dz <= 1; ++dz) enqueue(packKey(x + dx, y + dy, z + dz));
          break;
        }
      }
    }
    changed_.notify_all();
    if (!seed && step == Step::Later) {
      // Near the cap (the painting's own leaves come first) or stale (the painting's next
      // query updates the cache): look again later.
      lock.unlock();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      lock.lock();
    }
  }
}

BandPrefill::Step BandPrefill::seedBatch(std::vector<std::uint64_t>& keys) {
  // Levels closer than half a leaf share their seeds' leaves: one seed level per cluster
  // (painting with jittered levels uses thousands of them).
  std::vector<double> levels;
  {
    ShardedSharedLock lock(cache_.mutex);
    for (const double level : cache_.levels)
      if (levels.empty() || level > levels.back() + 0.5 * kLeafDim * cache_.lattice.h) levels.push_back(level);
  }
  const TriangleMesh& mesh = cache_.exact.meshDistance().mesh();
  const std::size_t stride = std::max<std::size_t>(1, mesh.triangles.size() / kSeedsPerLevel);
  const std::size_t end = std::min(mesh.triangles.size(), seedCursor_ + kSeedBatch * stride);
  FieldQueryHint hint;
  for (std::size_t t = seedCursor_; t < end; t += stride) {
    const auto& tri = mesh.triangles[t];
    const Vec3 centroid = (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
    const Vec3 up = cache_.exact.sampleProxy(centroid, &hint).gradient.normalized();
    for (const double level : levels) {
      Cell c;
      if (cache_.lattice.locate(centroid + level * up, c)) keys.push_back(leafKeyOfVoxel(c.i[0], c.i[1], c.i[2]));
    }
  }
  seedCursor_ = end;
  return end >= mesh.triangles.size() ? Step::Inside : Step::Later;
}

BandPrefill::Step BandPrefill::fillLeaf(std::uint64_t key) {
  FieldCache::Impl& m = cache_;
  {
    ShardedSharedLock lock(m.mutex);
    // Stale: the painting brings the cache up to date on its next query (a sculpt update
    // under the exclusive lock is not for a low-priority thread).
    if (m.sculpts.stale()) return Step::Later;
    if (m.leaves.size() >= m.capLeaves - m.capLeaves / 4) return Step::Later;
  }
  m.ensureLeaf(key, true);
  {
    ShardedSharedLock lock(m.mutex);
    if (m.sculpts.stale()) return Step::Later;  // decided for an older field: again
    const CacheLeaf* leaf = m.leaves.find(key);
    if (!leaf || leaf->band.load(std::memory_order_acquire) != CacheLeaf::kInside) return Step::Outside;
  }
  // The proxy samples (nearly all of a fill's time) without any lock, serpentine so each
  // query starts near the last; then the voxels under the shared lock, briefly.
  const int ox = unpackKeyAxis(key, 0) * kLeafDim, oy = unpackKeyAxis(key, 1) * kLeafDim,
            oz = unpackKeyAxis(key, 2) * kLeafDim;
  std::vector<FieldSample> proxy(kLeafVoxels);
  FieldQueryHint hint;
  for (int x = 0; x < kLeafDim; ++x)
    for (int y = 0; y < kLeafDim; ++y) {
      if (interrupt_.load(std::memory_order_relaxed)) return Step::Interrupted;
      for (int step = 0; step < kLeafDim; ++step) {
        const int z = (y & 1) ? kLeafDim - 1 - step : step;
        proxy[voxelOffsetInLeaf(ox + x, oy + y, oz + z)] =
            m.exact.sampleProxy(m.lattice.voxelWorld(ox + x, oy + y, oz + z), &hint);
      }
    }
  return m.storeProxySamples(key, proxy.data()) ? Step::Inside : Step::Later;
}

}  // namespace overcoat
