#pragma once
// Collects one stroke while it is drawn: window-pixel points with their pressure, ready to
// become a ScriptAction on release. Points closer than minSpacingPixels to the previous
// one are dropped (a held pen would otherwise pile up points the embedder must refine).

#include <optional>
#include <vector>

#include "geometry/camera.h"

namespace overcoat::app {

struct StrokeCaptureOptions {
  double minSpacingPixels = 1.5;
  // Pressure from speed (no tablet): full pressure at rest, down to minPressure at
  // fullSpeedPixelsPerSecond and beyond, smoothed so one fast event does not notch the width.
  double fullSpeedPixelsPerSecond = 2500.0;
  double minPressure = 0.25;
  double smoothing = 0.35;  // weight of the new sample
};

class StrokeCapture {
 public:
  explicit StrokeCapture(StrokeCaptureOptions options = {}) : options_(options) {}

  // Starts a stroke at pWindow (pixels, origin top-left) at time tSeconds.
  void begin(const Vec2& pWindow, double tSeconds);
  // Adds a point. tabletPressure: the pen's pressure (0..1) when a tablet reports one;
  // otherwise pressure is 1, or from speed when fromSpeed.
  void add(const Vec2& pWindow, double tSeconds, std::optional<double> tabletPressure, bool fromSpeed);

  bool active() const { return active_; }
  // Ends the stroke and hands over its points and pressures (at least one point).
  void end(std::vector<Vec2>& sPixels, std::vector<double>& pressure);
  void cancel() { active_ = false; points_.clear(); pressure_.clear(); }

  const std::vector<Vec2>& points() const { return points_; }
  const std::vector<double>& pressures() const { return pressure_; }

 private:
  StrokeCaptureOptions options_;
  bool active_ = false;
  std::vector<Vec2> points_;
  std::vector<double> pressure_;
  double lastTime_ = 0.0;
  double speedPressure_ = 1.0;
};

}  // namespace overcoat::app
