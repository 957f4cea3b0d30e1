#include "app/frame_stats.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "util/durable_file.h"

namespace overcoat::app {
namespace {

double ms(FrameStats::Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

// Nearest-rank quantile; 0 for none.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(q * double(v.size())));
  return v[std::min(v.size() - 1, i == 0 ? 0 : i - 1)];
}

nlohmann::json summary(const std::vector<double>& v) {
  return {{"median", quantile(v, 0.5)}, {"p95", quantile(v, 0.95)}, {"max", quantile(v, 1.0)}, {"count", v.size()}};
}

}  // namespace

void FrameStats::strokeReleased(std::uint64_t id, Clock::time_point at, std::size_t points) {
  Stroke s;
  s.id = id;
  s.released = at;
  s.points = points;
  pending_.push_back(s);
}

void FrameStats::strokeEmbedded(std::uint64_t id, std::uint64_t revision, bool embedded) {
  for (auto it = pending_.begin(); it != pending_.end(); ++it) {
    if (it->id != id) continue;
    if (!embedded) {
      pending_.erase(it);
      return;
    }
    it->embedded = true;
    it->embeddedAt = Clock::now();
    it->revision = revision;
    return;
  }
}

void FrameStats::frameEnded(Clock::time_point at, double frameSeconds, std::uint64_t shownRevision,
                            const FrameTimings* render) {
  frameMs_.push_back(1e3 * frameSeconds);
  if (render) {
    viewFrameMs_.push_back(1e3 * frameSeconds);
    splats_ = std::max(splats_, render->splats);
    renderMs_.push_back(1e3 * (render->generateSeconds + render->sortSeconds + render->drawSeconds +
                               render->overlaySeconds + render->readbackSeconds));
    generateMs_.push_back(1e3 * render->generateSeconds);
    sortMs_.push_back(1e3 * render->sortSeconds);
    drawMs_.push_back(1e3 * render->drawSeconds);
    binMs_.push_back(1e3 * render->binSeconds);
    overlayMs_.push_back(1e3 * render->overlaySeconds);
    readbackMs_.push_back(1e3 * render->readbackSeconds);
  }
  while (!pending_.empty() && pending_.front().embedded && pending_.front().revision <= shownRevision) {
    const Stroke& s = pending_.front();
    shown_.push_back({s.points, ms(s.embeddedAt - s.released), ms(at - s.released)});
    pending_.pop_front();
  }
}

void FrameStats::write(const std::string& path) const {
  nlohmann::json strokes = nlohmann::json::array();
  for (const Shown& s : shown_)
    strokes.push_back({{"points", s.points},
                       {"release_to_embedded_ms", s.releaseToEmbeddedMs},
                       {"release_to_shown_ms", s.releaseToShownMs}});
  const nlohmann::json out = {
      {"frame_ms", summary(frameMs_)},
      {"view_frame_ms", summary(viewFrameMs_)},
      {"render_ms", summary(renderMs_)},
      {"renderer_ms",
       {{"generate", quantile(generateMs_, 0.5)},
        {"sort", quantile(sortMs_, 0.5)},
        {"draw", quantile(drawMs_, 0.5)},
        {"bin", quantile(binMs_, 0.5)},
        {"overlay", quantile(overlayMs_, 0.5)},
        {"readback", quantile(readbackMs_, 0.5)}}},
      {"scene_update_ms", summary(sceneUpdateMs_)},
      {"open_ms", openSeconds_ < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(1e3 * openSeconds_)},
      {"strokes", strokes},
      {"strokes_pending", pending_.size()},
      {"splats", splats_}};
  writeFileDurably(path, out.dump(2) + "\n");
}

}  // namespace overcoat::app
