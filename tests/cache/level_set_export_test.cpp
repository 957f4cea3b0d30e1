// The exported level set opens as an OpenVDB level set and holds the canvas surface.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "cache/band_points.h"
#include "cache/level_set_export.h"
#include "cache/vdb_file.h"
#include "cache_fixtures.h"
#include "util/error.h"

using namespace overcoat;
namespace fs = std::filesystem;

namespace {
fs::path exportTempDir() {
  const fs::path d = fs::temp_directory_path() / ("overcoat_cache_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST_CASE("export writes a level set grid whose values and signs match the field", "[cache][export]") {
  const auto field = test::loadTestField("torus.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 128));
  const double h = cache.voxelSize();
  test::fillBandsFromVertices(cache);
  const fs::path file = exportTempDir() / "torus.vdb";
  const LevelSetExportReport report = writeLevelSetVdb(cache, file.string());
  CHECK(report.activeVoxels > 1000);
  CHECK(fs::exists(file));
  CHECK(fs::file_size(file) == report.fileBytes);
  for (const auto& entry : fs::directory_iterator(file.parent_path()))
    CHECK(entry.path().string().find(".tmp.") == std::string::npos);  // no temp left behind

  const std::vector<VdbGridSummary> grids = readVdbGridSummaries(file.string());
  REQUIRE(grids.size() == 1);
  CHECK(grids[0].name == "surface");
  CHECK(grids[0].gridClass == "level set");
  CHECK(grids[0].valueType == "float");
  CHECK(grids[0].voxelSize == Approx(h));
  CHECK(grids[0].background == Approx(3.0 * h));
  CHECK(grids[0].activeVoxels == report.activeVoxels);

  // In the band: the field, to float precision at voxel centres and trilinear in between.
  const BandPoints band = sampleBandPoints(*field, 0.0, 2.0 * h, 500, 51);
  const std::vector<double> v = sampleVdbGrid(file.string(), "surface", band.pointsWorld);
  std::vector<FieldSample> cached;
  cache.sampleBatch(band.pointsWorld, cached);
  for (std::size_t i = 0; i < v.size(); ++i) CHECK(std::abs(v[i] - band.samples[i].value) <= 0.1 * h);
  // Beyond the band: +-background with the right sign (the sign flood fill), inside the tube too.
  const Vec3 c = field->bounds().center();
  const std::vector<Vec3> probes = {c + Vec3(1.0, 0.0, 0.0) /* tube core */, c /* the hole */,
                                    c + Vec3(3.0, 3.0, 3.0) /* far outside */};
  const std::vector<double> s = sampleVdbGrid(file.string(), "surface", probes);
  CHECK(s[0] == Approx(-3.0 * h));
  CHECK(s[1] == Approx(3.0 * h));
  CHECK(s[2] == Approx(3.0 * h));
  fs::remove_all(file.parent_path());
}

TEST_CASE("export errors name the file and leave nothing behind", "[cache][export]") {
  const auto field = test::loadTestField("sphere.obj");
  FieldCache cache(*field, test::optionsAcross(*field, 64));
  test::fillBandsFromVertices(cache);
  CHECK_THROWS_AS(writeLevelSetVdb(cache, "/nonexistent-dir/x.vdb"), IoError);
  CHECK_THROWS_WITH(writeLevelSetVdb(cache, "/nonexistent-dir/x.vdb"), Catch::Contains("/nonexistent-dir/x.vdb"));
  CHECK_THROWS_AS(readVdbGridSummaries("/nonexistent-dir/x.vdb"), IoError);
  const fs::path dir = exportTempDir();
  const fs::path file = dir / "s.vdb";
  writeLevelSetVdb(cache, file.string());
  CHECK_THROWS_AS(sampleVdbGrid(file.string(), "density", {Vec3::Zero()}), FormatError);
  fs::remove_all(dir);
}

TEST_CASE("a .vdb is written beside its target and renamed over it, never into it", "[cache][export][atomic]") {
  // A hard link to the old file shares its inode: an in-place write would change it.
  const auto field = test::loadTestField("sphere.obj");
  FieldCache coarse(*field, test::optionsAcross(*field, 32)), fine(*field, test::optionsAcross(*field, 64));
  test::fillBandsFromVertices(coarse);
  test::fillBandsFromVertices(fine);
  const fs::path dir = exportTempDir() / "durable";
  fs::create_directories(dir);
  const fs::path file = dir / "s.vdb", link = dir / "old.vdb";
  const std::uint64_t oldVoxels = writeLevelSetVdb(coarse, file.string()).activeVoxels;
  fs::create_hard_link(file, link);
  const std::uint64_t newVoxels = writeLevelSetVdb(fine, file.string()).activeVoxels;
  REQUIRE(oldVoxels != newVoxels);
  CHECK(readVdbGridSummaries(link.string()).at(0).activeVoxels == oldVoxels);
  CHECK(readVdbGridSummaries(file.string()).at(0).activeVoxels == newVoxels);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
  CHECK(files == 2);  // no temporary file left behind
  fs::remove_all(dir);
}
