#include "cache/vdb_file.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>

#include "util/error.h"

namespace overcoat {
namespace {

openvdb::GridPtrVecPtr readGrids(const std::string& path) {
  openvdb::initialize();
  try {
    openvdb::io::File file(path);
    file.open(false);  // read everything now: no delayed loading from a file we close
    openvdb::GridPtrVecPtr grids = file.getGrids();
    file.close();
    return grids;
  } catch (const openvdb::Exception& e) {
    throw IoError(path, "", std::string("cannot read the OpenVDB file: ") + e.what());
  }
}

}  // namespace

std::vector<VdbGridSummary> readVdbGridSummaries(const std::string& path) {
  std::vector<VdbGridSummary> out;
  const openvdb::GridPtrVecPtr grids = readGrids(path);  // held: the loop must not outlive it
  for (const openvdb::GridBase::Ptr& g : *grids) {
    VdbGridSummary s;
    s.name = g->getName();
    s.gridClass = openvdb::GridBase::gridClassToString(g->getGridClass());
    s.valueType = g->valueType();
    if (g->transform().isLinear() && g->hasUniformVoxels()) s.voxelSize = g->voxelSize()[0];
    s.activeVoxels = g->activeVoxelCount();
    if (const auto f = openvdb::GridBase::grid<openvdb::FloatGrid>(g)) {
      s.background = f->background();
      s.leaves = f->tree().leafCount();
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<double> sampleVdbGrid(const std::string& path, const std::string& gridName,
                                  const std::vector<Vec3>& points) {
  const openvdb::GridPtrVecPtr grids = readGrids(path);
  for (const openvdb::GridBase::Ptr& g : *grids) {
    if (g->getName() != gridName) continue;
    const auto f = openvdb::GridBase::grid<openvdb::FloatGrid>(g);
    if (!f) throw FormatError(path, "grid '" + gridName + "'", "is not a float grid");
    openvdb::tools::GridSampler<openvdb::FloatGrid, openvdb::tools::BoxSampler> sampler(*f);
    std::vector<double> out;
    out.reserve(points.size());
    for (const Vec3& p : points) out.push_back(sampler.wsSample(openvdb::Vec3d(p.x(), p.y(), p.z())));
    return out;
  }
  throw FormatError(path, "", "no grid named '" + gridName + "'");
}

}  // namespace overcoat
