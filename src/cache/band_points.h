#pragma once
// Random points in the band around a level of a field, with the field's exact samples
// there: the probe set of `overcoat compare`, the cache tests and the cache benchmark.

#include <cstdint>
#include <vector>

#include "field/canvas_field.h"

namespace overcoat {

struct BandPoints {
  std::vector<Vec3> pointsWorld;
  std::vector<FieldSample> samples;  // field.sample at each point
  std::size_t candidates = 0;        // points drawn to find them
};

// `count` points uniform in {x : |f(x) - level| <= halfWidth} (halfWidth in field units,
// world units for an unsculpted proxy), drawn from field.bounds() grown by |level| +
// halfWidth and kept by the field's own value. Deterministic for a seed. Throws
// ArgumentError when count is 0 or the band is too thin to find the points in
// 200 x count + 200,000 draws (known early from the acceptance rate of the first draws).
BandPoints sampleBandPoints(const CanvasField& field, double level, double halfWidth, std::size_t count,
                            std::uint64_t seed);

}  // namespace overcoat
