#include "cache/level_set_export.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tools/SignedFloodFill.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <system_error>

#include "util/durable_file.h"
#include "util/error.h"

namespace overcoat {

LevelSetExportReport writeLevelSetVdb(const FieldCache& cache, const std::string& path,
                                      const LevelSetExportOptions& options) {
  if (!std::isfinite(options.level)) throw ArgumentError("writeLevelSetVdb", "level must be finite");
  if (options.gridName.empty()) throw ArgumentError("writeLevelSetVdb", "grid name must not be empty");
  using Leaf = openvdb::FloatTree::LeafNodeType;
  const double h = cache.voxelSize();
  const float background = static_cast<float>(cache.bandHalfWidthVoxels() * h);

  openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(background);
  openvdb::math::Transform::Ptr xform = openvdb::math::Transform::createLinearTransform(h);
  const Vec3 origin = cache.voxelOriginWorld();  // the cache's voxel lattice, unchanged
  xform->postTranslate(openvdb::Vec3d(origin.x(), origin.y(), origin.z()));
  grid->setTransform(xform);
  grid->setName(options.gridName);
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  grid->insertMeta("creator", openvdb::StringMetadata("OverCoat-VDB"));
  grid->insertMeta("overcoat_level", openvdb::DoubleMetadata(options.level));
  openvdb::FloatTree& tree = grid->tree();
  for (const CachedLeaf& c : cache.residentLeaves(true)) {
    auto leaf = std::make_unique<Leaf>(openvdb::Coord(c.originIndex[0], c.originIndex[1], c.originIndex[2]),
                                       background, false);
    for (openvdb::Index i = 0; i < Leaf::SIZE; ++i) {
      const float v = static_cast<float>(c.values[i] - options.level);
      // The narrow band convention: active within the band, clamped to +-background beyond.
      if (std::abs(v) <= background)
        leaf->setValueOn(i, v);
      else
        leaf->setValueOff(i, v > 0.0f ? background : -background);
    }
    tree.addLeaf(leaf.release());
  }
  openvdb::tools::signedFloodFill(tree);  // inside tiles and voxels become -background
  openvdb::tools::pruneLevelSet(tree);

  LevelSetExportReport report;
  report.activeVoxels = grid->activeVoxelCount();
  report.leaves = tree.leafCount();

  DurableFile out(path);
  try {
    openvdb::initialize();  // registers the grid types for IO; idempotent
    openvdb::io::File file(out.tempPath());
    file.write(openvdb::GridCPtrVec{grid});
    file.close();
  } catch (const openvdb::Exception& e) {
    throw IoError(path, "", std::string("cannot write the level set: ") + e.what());
  }
  out.commit();
  std::error_code ec;
  report.fileBytes = static_cast<std::size_t>(std::filesystem::file_size(path, ec));
  return report;
}

}  // namespace overcoat
