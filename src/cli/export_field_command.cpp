// `overcoat export-field MESH_OR_PAINTING -o FILE.vdb [--proxy NAME] [--band W] [--voxel H]`:
// the canvas's zero level set as an OpenVDB level set grid (Blender, Houdini), filled
// through the sparse cache and written atomically.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "cache/field_cache.h"
#include "cache/level_set_export.h"
#include "cli/canvas_source.h"
#include "cli/cli_command.h"
#include "cli/command_interrupter.h"
#include "util/error.h"

namespace overcoat::cli {
namespace {

struct ExportFieldOptions {
  std::string source;
  std::string output;
  std::string proxy;
  double voxel = 0.0;  // world units; 0: the cache's default
  double band = 3.0;   // voxels
  bool quiet = false;
};


int runExportField(const ExportFieldOptions& o, bool voxelGiven) {
  std::string ext = std::filesystem::path(o.output).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".vdb") throw ArgumentError("-o", "must name a .vdb file, got '" + o.output + "'");
  // Before the (long) fill: the file will be written beside itself, then renamed.
  const std::filesystem::path dir = std::filesystem::absolute(o.output).parent_path();
  if (!std::filesystem::is_directory(dir)) throw IoError(o.output, "", "the directory " + dir.string() + " does not exist");
  if (voxelGiven && !(o.voxel > 0.0 && std::isfinite(o.voxel)))
    throw ArgumentError("--voxel", "must be a positive number of world units, got " + flagNumber(o.voxel));
  if (!(o.band >= 1.0 && o.band <= 64.0))
    throw ArgumentError("--band", "must be a number of voxels in [1, 64], got " + flagNumber(o.band));

  CommandInterrupter interrupter(o.quiet);  // Ctrl+C stops the fill; no .vdb is written then
  const std::unique_ptr<CanvasSource> source = loadCanvasSource(o.source, o.proxy);
  const ProxyField& field = *source->field;
  if (voxelGiven) checkVoxelsAcross(field, o.voxel);
  FieldCacheOptions options;
  options.voxelSize = voxelGiven ? o.voxel : 0.0;
  options.bandHalfWidthVoxels = o.band;
  options.memoryCapBytes = std::numeric_limits<std::size_t>::max();  // the whole band, no eviction
  options.exactAtFeatures = false;  // voxel values only: no cell test needed
  FieldCache cache(field, options);
  // Seeds on every part of the zero level: the proxy's vertices and the sculpt centerlines.
  std::vector<Vec3> seeds = field.meshDistance().mesh().vertices;
  for (const SculptStroke& s : field.sculpts()) seeds.insert(seeds.end(), s.pointsWorld.begin(), s.pointsWorld.end());
  cache.fillBands(seeds, &interrupter);  // Ctrl+C throws InterruptedError: nothing written
  const LevelSetExportReport report = writeLevelSetVdb(cache, o.output);
  std::printf("wrote %s: level set grid 'surface', voxel %g, band %g voxels, %llu active voxels in %zu leaves, %zu bytes\n",
              o.output.c_str(), cache.voxelSize(), o.band, static_cast<unsigned long long>(report.activeVoxels),
              report.leaves, report.fileBytes);
  return 0;
}

}  // namespace

CommandRegistration registerExportFieldCommand(CLI::App& parent) {
  auto opt = std::make_shared<ExportFieldOptions>();
  CLI::App* app = parent.add_subcommand("export-field", "Write the canvas surface as an OpenVDB level set (.vdb)");
  app->add_option("MESH_OR_PAINTING", opt->source, "Proxy mesh file, or a painting (.json)")->required();
  app->add_option("-o,--output", opt->output, "Output .vdb file (written atomically)")->required();
  app->add_option("--proxy", opt->proxy, "Proxy to export (default: the only one)");
  app->add_option("--band", opt->band, "Narrow band half-width, voxels (default 3)");
  CLI::Option* voxel = app->add_option("--voxel", opt->voxel, "Voxel size, world units (default: bbox diagonal / 256)");
  addQuietFlag(*app, opt->quiet);
  return {app, [opt, voxel]() { return runExportField(*opt, voxel->count() > 0); }};
}

}  // namespace overcoat::cli
