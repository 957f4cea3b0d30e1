#include "cache/band_points.h"

#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "util/error.h"

namespace overcoat {

BandPoints sampleBandPoints(const CanvasField& field, double level, double halfWidth, std::size_t count,
                            std::uint64_t seed) {
  if (count == 0) throw ArgumentError("sampleBandPoints", "the number of points must be positive");
  if (!std::isfinite(level) || !(halfWidth > 0.0) || !std::isfinite(halfWidth))
    throw ArgumentError("sampleBandPoints", "level must be finite and the half-width positive");
  const Aabb box = field.bounds().expanded(std::abs(level) + halfWidth);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t maxCandidates = 200 * count + 200000;

  BandPoints out;
  std::vector<Vec3> candidates;
  std::vector<FieldSample> samples;
  while (out.pointsWorld.size() < count) {
    // Give up as soon as the acceptance rate seen so far says the limit will not do.
    const double found = static_cast<double>(out.pointsWorld.size());
    const bool hopeless = out.candidates >= 50000 &&
                          static_cast<double>(out.candidates) * count > static_cast<double>(maxCandidates) * std::max(found, 1.0);
    if (hopeless || out.candidates >= maxCandidates) {
      std::ostringstream why;
      why << "the band within " << halfWidth << " of level " << level << " fills "
          << 100.0 * found / static_cast<double>(out.candidates) << "% of the sampling box: " << found
          << " points in " << out.candidates << " draws, and " << count << " points may take at most "
          << maxCandidates << " draws";
      throw ArgumentError("sampleBandPoints", why.str());
    }
    // Draw serially (the seed fixes the sequence), evaluate in parallel.
    candidates.resize(4096);
    for (Vec3& p : candidates) p = box.lo + Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(box.extent());
    field.sampleBatch(candidates, samples);
    for (std::size_t i = 0; i < candidates.size() && out.pointsWorld.size() < count; ++i) {
      ++out.candidates;
      if (std::abs(samples[i].value - level) > halfWidth) continue;
      out.pointsWorld.push_back(candidates[i]);
      out.samples.push_back(samples[i]);
    }
  }
  return out;
}

}  // namespace overcoat
