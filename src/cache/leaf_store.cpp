#include "cache/leaf_store.h"

#include <openvdb/openvdb.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <unordered_map>

#include "cache/background_priority.h"

namespace overcoat {
namespace {

using SampleTree = openvdb::tree::Tree4<openvdb::Vec4i, 5, 4, 3>::Type;
using SampleLeaf = SampleTree::LeafNodeType;
static_assert(sizeof(openvdb::Vec4i) == sizeof(VoxelSample));

}  // namespace

int CacheLeaf::filledCount() const {
  int n = 0;
  for (const auto& w : filled) n += std::popcount(w.load(std::memory_order_relaxed));
  return n;
}

// Empty leaves made ahead of need by a thread of their own. The first touch of fresh memory
// is what a new leaf costs: measured on this project's 2-core VM, 9 us per 4 KB page, so 24 us
// a leaf made on the query's thread (under the exclusive lock) against 1 us once its pages
// are touched. The thread touches them on the idle core. A leaf is all zeros whoever made
// it, so nothing a query answers depends on the pool.
class LeafPool {
 public:
  struct Made {
    std::unique_ptr<SampleLeaf> node;
    std::unique_ptr<CacheLeaf> leaf;
  };
  static Made make() {
    return {std::make_unique<SampleLeaf>(openvdb::Coord(0), openvdb::Vec4i(0), false), std::make_unique<CacheLeaf>()};
  }

  explicit LeafPool(std::size_t target) : target_(target) {}
  ~LeafPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (worker_.joinable()) worker_.join();
  }

  // A made leaf: from the pool when it has one, else made here.
  Made take() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!worker_.joinable() && target_ > 0) worker_ = std::thread([this] { run(); });
      if (!ready_.empty()) {
        Made m = std::move(ready_.back());
        ready_.pop_back();
        if (ready_.size() <= target_ / 2) wake_.notify_one();
        return m;
      }
      ++madeOnDemand_;
      if (target_ > 0) wake_.notify_one();
    }
    return make();
  }
  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return ready_.size();
  }
  std::size_t madeOnDemand() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return madeOnDemand_;
  }

 private:
  void run() {
    // It holds no cache lock, so a query that finds the pool empty only makes its own leaf.
    lowerThisThreadsPriority();
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return stop_ || ready_.size() <= target_ / 2; });  // a pool of one refills too
      if (stop_) return;
      while (!stop_ && ready_.size() < target_) {
        lock.unlock();
        Made m = make();
        lock.lock();
        ready_.push_back(std::move(m));
      }
    }
  }

  const std::size_t target_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Made> ready_;
  std::size_t madeOnDemand_ = 0;
  bool stop_ = false;
  std::thread worker_;
};

struct LeafStore::Tree {
  explicit Tree(std::size_t poolLeaves) : pool(poolLeaves) {}
  SampleTree tree{openvdb::Vec4i(0)};
  std::unordered_map<std::uint64_t, std::unique_ptr<CacheLeaf>> leaves;
  LeafPool pool;  // last: its thread stops before the rest goes
};

LeafStore::LeafStore(std::size_t poolLeaves) : tree_(std::make_unique<Tree>(poolLeaves)) { table_.resize(64); }
LeafStore::~LeafStore() { clear(); }

CacheLeaf* LeafStore::insert(std::uint64_t key) {
  if (CacheLeaf* found = find(key)) return found;
  const openvdb::Coord origin(unpackKeyAxis(key, 0) * kLeafDim, unpackKeyAxis(key, 1) * kLeafDim,
                              unpackKeyAxis(key, 2) * kLeafDim);
  LeafPool::Made made = tree_->pool.take();
  made.node->setOrigin(origin);
  SampleLeaf* node = made.node.release();
  tree_->tree.addLeaf(node);
  std::unique_ptr<CacheLeaf> leaf = std::move(made.leaf);
  for (int k = 0; k < 3; ++k) leaf->origin[k] = origin[k];
  leaf->voxels = reinterpret_cast<VoxelSample*>(node->buffer().data());
  leaf->serial = nextSerial_++;
  CacheLeaf* raw = leaf.get();
  tree_->leaves.emplace(key, std::move(leaf));
  tableInsert(key, raw);
  return raw;
}

void LeafStore::erase(std::uint64_t key) {
  const auto it = tree_->leaves.find(key);
  if (it == tree_->leaves.end()) return;
  const CacheLeaf& leaf = *it->second;
  delete tree_->tree.stealNode<SampleLeaf>(openvdb::Coord(leaf.origin[0], leaf.origin[1], leaf.origin[2]),
                                           openvdb::Vec4i(0), false);
  tableErase(key);
  tree_->leaves.erase(it);
}

void LeafStore::clear() {
  tree_->tree.clear();
  tree_->leaves.clear();
  table_.assign(64, Slot{});
  size_ = 0;
}

void LeafStore::forEach(const std::function<void(std::uint64_t, CacheLeaf&)>& visit) const {
  for (const auto& [key, leaf] : tree_->leaves) visit(key, *leaf);
}

void LeafStore::forEachMeeting(const VoxelLattice& lattice, const Aabb& box,
                               const std::function<void(CacheLeaf&)>& visit) const {
  int lo[3], hi[3];
  const double span = lattice.regionKeyRange(box, kLeafLog2, lo, hi);
  const auto meets = [&](const CacheLeaf& leaf) {
    return lattice.regionBoxWorld(leaf.origin[0], leaf.origin[1], leaf.origin[2], kLeafDim).intersects(box);
  };
  if (span > 4.0 * double(size_) + 64.0) {
    // A box larger than the cache: walk the leaves instead of the keys.
    for (const auto& [key, leaf] : tree_->leaves)
      if (meets(*leaf)) visit(*leaf);
    return;
  }
  for (int x = lo[0]; x <= hi[0]; ++x)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int z = lo[2]; z <= hi[2]; ++z)
        if (CacheLeaf* leaf = find(packKey(x, y, z)); leaf && meets(*leaf)) visit(*leaf);
}

std::size_t LeafStore::evictTo(std::size_t target, std::uint32_t protectedStamp) {
  if (size_ <= target) return 0;
  std::vector<std::pair<std::uint32_t, std::uint64_t>> order;  // (last use, key)
  order.reserve(size_);
  for (const auto& [key, leaf] : tree_->leaves) {
    const std::uint32_t use = leaf->lastUse.load(std::memory_order_relaxed);
    if (use != protectedStamp) order.emplace_back(use, key);
  }
  std::sort(order.begin(), order.end());
  std::size_t evicted = 0;
  for (const auto& entry : order) {
    if (size_ <= target) break;
    erase(entry.second);
    ++evicted;
  }
  return evicted;
}

std::size_t LeafStore::memoryBytes() const {
  return tree_->tree.memUsage() + tree_->leaves.size() * (sizeof(CacheLeaf) + 3 * sizeof(void*)) +
         table_.capacity() * sizeof(Slot);
}

std::size_t LeafStore::pooledLeaves() const { return tree_->pool.size(); }
std::size_t LeafStore::leavesMadeOnDemand() const { return tree_->pool.madeOnDemand(); }

std::size_t LeafStore::bytesPerLeaf() {
  return SampleLeaf(openvdb::Coord(0), openvdb::Vec4i(0), false).memUsage() + sizeof(CacheLeaf) + 5 * sizeof(void*);
}

void LeafStore::tableInsert(std::uint64_t key, CacheLeaf* leaf) {
  if (2 * (size_ + 1) > table_.size()) {
    std::vector<Slot> old(table_.size() * 2);
    old.swap(table_);
    size_ = 0;
    for (const Slot& s : old)
      if (s.key != kEmpty) tableInsert(s.key, s.leaf);
  }
  const std::size_t mask = table_.size() - 1;
  std::size_t i = hash(key) & mask;
  while (table_[i].key != kEmpty && table_[i].key != key) i = (i + 1) & mask;
  if (table_[i].key == kEmpty) ++size_;
  table_[i] = {key, leaf};
}

void LeafStore::tableErase(std::uint64_t key) {
  const std::size_t mask = table_.size() - 1;
  std::size_t i = hash(key) & mask;
  while (table_[i].key != key) {
    if (table_[i].key == kEmpty) return;
    i = (i + 1) & mask;
  }
  // Backward-shift deletion keeps every probe chain intact.
  for (std::size_t j = (i + 1) & mask;; j = (j + 1) & mask) {
    if (table_[j].key == kEmpty) break;
    const std::size_t home = hash(table_[j].key) & mask;
    if (((j - home) & mask) >= ((j - i) & mask)) {
      table_[i] = table_[j];
      i = j;
    }
  }
  table_[i] = Slot{};
  --size_;
}

}  // namespace overcoat
