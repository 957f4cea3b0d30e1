#pragma once
// Frame statistics of a scripted run (`overcoat-app ... --play E.json --stats STATS.json`,
// docs/app.md): every frame's wall time, the renderer's own timings on the frames that drew
// the view, and per painted stroke the time from the pen's release to the first frame on
// screen that shows the embedded stroke. GL-free; the app feeds it.
//
// Strokes are matched by the id the app gives each at release.

#include <chrono>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "render/painting_renderer.h"

namespace overcoat::app {

class FrameStats {
 public:
  using Clock = std::chrono::steady_clock;

  // Stroke `id` (a stroke or sculpt) left the pen and was handed to the worker.
  void strokeReleased(std::uint64_t id, Clock::time_point at, std::size_t points);
  // Stroke `id` became document revision `revision` (embedded: true), or was refused
  // (false: it is dropped from the figures). An id not pending is ignored.
  void strokeEmbedded(std::uint64_t id, std::uint64_t revision, bool embedded);
  // Another document was opened: its revisions start afresh, so strokes not yet shown are
  // dropped from the figures.
  void documentReplaced() { pending_.clear(); }
  // A frame ended (buffers swapped) at `at` after `frameSeconds` of work, showing the view
  // rendered from document revision `shownRevision`. `render` is set on frames that drew
  // the view.
  void frameEnded(Clock::time_point at, double frameSeconds, std::uint64_t shownRevision, const FrameTimings* render);
  // The view's scene was brought up to date with the document in `seconds`.
  void sceneUpdated(double seconds) { sceneUpdateMs_.push_back(1e3 * seconds); }
  // The document was open and first shown, `seconds` after the app started.
  void opened(double seconds) { openSeconds_ = seconds; }

  // {"frame_ms": {"median", "p95", "max", "count"}, "view_frame_ms": {...} (the frames that
  //  drew the view), "render_ms": {...} (the renderer's part of those), "renderer_ms":
  //  {"generate", "sort", "draw", "overlay", "readback"} (medians), "scene_update_ms": {...}, "open_ms",
  //  "strokes": [{"points", "release_to_shown_ms", "release_to_embedded_ms"}, ...],
  //  "strokes_pending": n, "splats": the most drawn in a frame}. Written durably; throws IoError.
  void write(const std::string& path) const;

 private:
  struct Stroke {
    std::uint64_t id = 0;
    Clock::time_point released;
    std::size_t points = 0;
    bool embedded = false;
    Clock::time_point embeddedAt;
    std::uint64_t revision = 0;
  };
  std::deque<Stroke> pending_;  // released, not yet shown
  struct Shown {
    std::size_t points;
    double releaseToEmbeddedMs, releaseToShownMs;
  };
  std::vector<Shown> shown_;
  std::vector<double> sceneUpdateMs_, frameMs_, viewFrameMs_, renderMs_;
  std::vector<double> generateMs_, sortMs_, drawMs_, binMs_, overlayMs_, readbackMs_;
  double openSeconds_ = -1.0;
  std::size_t splats_ = 0;
};

}  // namespace overcoat::app
