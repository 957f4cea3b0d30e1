#include "app/painting_exports.h"

#include <limits>

#include "cache/field_cache.h"
#include "cache/level_set_export.h"
#include "util/durable_file.h"
#include "paint/curve_export.h"
#include "util/error.h"

namespace overcoat::app {

void exportCurvesObj(const Painting& painting, const std::string& source, const std::string& path) {
  writeFileDurably(path, strokesToObj(painting, source));
}

void exportCurvesJson(const Painting& painting, const std::string& source, const std::string& path) {
  writeFileDurably(path, strokesToCurvesJson(painting, source).dump(2) + "\n");
}

void exportFieldVdb(const DocumentCanvas& canvas, const std::string& proxy, const std::string& path,
                    Interrupter* interrupter) {
  const ProxyField* field = canvas.exactField(proxy);
  if (!field) throw ArgumentError("proxy '" + proxy + "'", "has no field to export: " + canvas.error(proxy));
  FieldCacheOptions options;
  options.memoryCapBytes = std::numeric_limits<std::size_t>::max();  // the whole band, no eviction
  options.exactAtFeatures = false;                                   // voxel values only
  FieldCache cache(*field, options);
  // Seeds on every part of the zero level: the proxy's vertices and the sculpt centerlines.
  std::vector<Vec3> seeds = field->meshDistance().mesh().vertices;
  for (const SculptStroke& s : field->sculpts()) seeds.insert(seeds.end(), s.pointsWorld.begin(), s.pointsWorld.end());
  cache.fillBands(seeds, interrupter);
  writeLevelSetVdb(cache, path);
}

}  // namespace overcoat::app
