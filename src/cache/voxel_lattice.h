#pragma once
// The cache's voxel lattice: voxel (i,j,k) sits at originWorld + h (i,j,k). Voxels are grouped
// in leaves of 8^3 (OpenVDB's leaf size) and leaves in blocks of 4^3 leaves (32^3 voxels), each
// named by a 64-bit key. A query point lies in one trilinear cell, named by its lower corner.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "geometry/aabb.h"
#include "geometry/vec3.h"

namespace overcoat {

constexpr int kLeafLog2 = 3;   // 8 voxels per leaf edge
constexpr int kLeafDim = 1 << kLeafLog2;
constexpr int kLeafVoxels = kLeafDim * kLeafDim * kLeafDim;
constexpr int kBlockLog2 = 5;  // 32 voxels per block edge: the tracer skips whole blocks
// Voxel indices stay within +-2^22 so that keys (21 bits per axis) never wrap.
constexpr double kMaxVoxelIndex = static_cast<double>(1 << 22);

// A leaf or block key: its origin shifted right by log2 of its size, 21 bits per axis.
inline std::uint64_t packKey(int x, int y, int z) {
  constexpr std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
  return ((std::uint64_t(x) & mask) << 42) | ((std::uint64_t(y) & mask) << 21) | (std::uint64_t(z) & mask);
}
inline int unpackKeyAxis(std::uint64_t key, int axis) {
  const int shift = 42 - 21 * axis;
  const std::int64_t v = static_cast<std::int64_t>((key >> shift) & ((std::uint64_t(1) << 21) - 1));
  return static_cast<int>(v >= (std::int64_t(1) << 20) ? v - (std::int64_t(1) << 21) : v);
}
inline std::uint64_t leafKeyOfVoxel(int x, int y, int z) {
  return packKey(x >> kLeafLog2, y >> kLeafLog2, z >> kLeafLog2);
}
inline std::uint64_t blockKeyOfVoxel(int x, int y, int z) {
  return packKey(x >> kBlockLog2, y >> kBlockLog2, z >> kBlockLog2);
}
// Index of voxel (x,y,z) inside its leaf: x * 64 + y * 8 + z (OpenVDB's order).
inline int voxelOffsetInLeaf(int x, int y, int z) {
  return ((x & (kLeafDim - 1)) << 6) | ((y & (kLeafDim - 1)) << 3) | (z & (kLeafDim - 1));
}

// The trilinear cell holding a point: lower corner voxel and the fractions along each axis.
struct Cell {
  int i[3];
  double t[3];
};

struct VoxelLattice {
  Vec3 originWorld = Vec3::Zero();  // world position of voxel (0,0,0)
  double h = 1.0;                   // voxel size, world units
  double invH = 1.0;

  // The cell holding pWorld; false for a point off the lattice's index range (or NaN).
  bool locate(const Vec3& pWorld, Cell& c) const {
    for (int k = 0; k < 3; ++k) {
      const double u = (pWorld[k] - originWorld[k]) * invH;
      if (!(std::abs(u) < kMaxVoxelIndex)) return false;
      const double f = std::floor(u);
      c.i[k] = static_cast<int>(f);
      c.t[k] = u - f;
    }
    return true;
  }
  // Continuous voxel coordinates of pWorld (voxel centres at integers).
  Vec3 voxelCoordinates(const Vec3& pWorld) const { return (pWorld - originWorld) * invH; }
  Vec3 voxelWorld(int x, int y, int z) const { return originWorld + h * Vec3(double(x), double(y), double(z)); }
  // The region the cells of a leaf (or block) cover: from its first voxel (x,y,z) to `dim`
  // voxels further along each axis. Its centre, half diagonal and box, world units.
  Vec3 regionCentreWorld(int x, int y, int z, int dim) const {
    const double half = 0.5 * dim;
    return originWorld + h * Vec3(x + half, y + half, z + half);
  }
  double regionHalfDiagonalWorld(int dim) const { return 0.8660254037844387 * dim * h; }
  // The keys (packKey of region indices) of the regions of 2^log2 voxels whose cells may meet
  // boxWorld, as an index range per axis: one region more on the - side, whose cells reach
  // into the next. Returns how many keys the range holds.
  double regionKeyRange(const Aabb& boxWorld, int log2, int lo[3], int hi[3]) const {
    double span = 1.0;
    for (int k = 0; k < 3; ++k) {
      const double a = std::clamp((boxWorld.lo[k] - originWorld[k]) * invH, -kMaxVoxelIndex, kMaxVoxelIndex);
      const double b = std::clamp((boxWorld.hi[k] - originWorld[k]) * invH, -kMaxVoxelIndex, kMaxVoxelIndex);
      lo[k] = (static_cast<int>(std::floor(a)) - 1) >> log2;
      hi[k] = static_cast<int>(std::ceil(b)) >> log2;
      span *= double(hi[k] - lo[k] + 1);
    }
    return span;
  }
  Aabb regionBoxWorld(int x, int y, int z, int dim) const {
    Aabb box;
    box.extend(voxelWorld(x, y, z));
    box.extend(voxelWorld(x + dim, y + dim, z + dim));
    return box;
  }
};

}  // namespace overcoat
