#include "app/stroke_capture.h"

#include <algorithm>

namespace overcoat::app {

void StrokeCapture::begin(const Vec2& pWindow, double tSeconds) {
  active_ = true;
  points_.assign(1, pWindow);
  pressure_.assign(1, 1.0);
  lastTime_ = tSeconds;
  speedPressure_ = 1.0;
}

void StrokeCapture::add(const Vec2& pWindow, double tSeconds, std::optional<double> tabletPressure, bool fromSpeed) {
  if (!active_) return;
  const double step = (pWindow - points_.back()).norm();
  if (step < options_.minSpacingPixels) return;
  double p = 1.0;
  if (tabletPressure) {
    p = std::clamp(*tabletPressure, 0.0, 1.0);
  } else if (fromSpeed) {
    const double dt = std::max(tSeconds - lastTime_, 1e-3);
    const double speed = step / dt;
    const double target = 1.0 - (1.0 - options_.minPressure) * std::min(speed / options_.fullSpeedPixelsPerSecond, 1.0);
    speedPressure_ += options_.smoothing * (target - speedPressure_);
    p = speedPressure_;
  }
  // The first point takes the pressure of the second: there is no speed before moving.
  if (points_.size() == 1) pressure_[0] = p;
  points_.push_back(pWindow);
  pressure_.push_back(p);
  lastTime_ = tSeconds;
}

void StrokeCapture::end(std::vector<Vec2>& sPixels, std::vector<double>& pressure) {
  sPixels = std::move(points_);
  pressure = std::move(pressure_);
  points_.clear();
  pressure_.clear();
  active_ = false;
}

}  // namespace overcoat::app
