#include "controllers/convergence.h"

#include <algorithm>
#include <cmath>

#include "stereo/landmark_selector.h"

namespace smart {

bool huntsAcrossZero(std::span<const double> errors_deg, int frames, double pixel_deg) {
  if (frames < 2 || static_cast<int>(errors_deg.size()) < frames) return false;
  bool below = false, above = false;
  for (const double e : errors_deg.last(static_cast<size_t>(frames))) {
    if (!(std::abs(e) < pixel_deg)) return false;
    below |= e < 0;
    above |= e > 0;
  }
  return below && above;
}

bool ConvergenceReading::converged() const {
  return on_target[0] && on_target[1] && vertical_on_target && settled;
}

double ConvergenceReading::worstHorizontalDeg() const {
  return std::max(std::abs(horizontal_deg[0]), std::abs(horizontal_deg[1]));
}

void ConvergenceMonitor::restart() {
  for (auto& h : history_) h.clear();
}

ConvergenceReading ConvergenceMonitor::update(const PinholeCamera& camera,
                                              const cv::Point2d (&position)[2], Eye master,
                                              const JointVector& v) {
  const double deg = 180.0 / M_PI;
  ConvergenceReading r;
  for (int e = 0; e < 2; ++e)
    r.horizontal_deg[e] = camera.horizontalAngle(toContinuousPixel(position[e]).x()) * deg;
  r.vertical_deg =
      camera.verticalAngle(toContinuousPixel(position[static_cast<int>(master)]).y()) * deg;
  // Hunting by whole pixels: the renderer has no anti-aliasing, so the measured position moves
  // in whole-pixel steps on some objects (ConvergenceParams::hunting_frames).
  const double pixel_deg = std::atan(1.0 / camera.fx) * deg;
  bool hunting[2];
  for (int e = 0; e < 2; ++e) {
    history_[e].push_back(r.horizontal_deg[e]);
    hunting[e] = huntsAcrossZero(history_[e], params_.hunting_frames, pixel_deg);
    r.on_target[e] = std::abs(r.horizontal_deg[e]) < params_.horizontal_deg || hunting[e];
  }
  // Settled: the eyes and the neck pan have stopped (they move the horizontal errors, held to a
  // fraction of a pixel); the neck tilt, whose servo approaches slowly, may still be moving if
  // the vertical error stays within bounds over the next control period at its speed. A hunting
  // eye moves back and forth by a pixel: it is never still, and need not be.
  const double tilt_next_deg = std::abs(r.vertical_deg) + std::abs(v[1]) * control_period_s_ * deg;
  const double still = params_.settled_velocity_rad_s;
  r.settled = std::abs(v[0]) < still && (std::abs(v[2]) < still || hunting[0]) &&
              (std::abs(v[3]) < still || hunting[1]) && tilt_next_deg < params_.vertical_deg;
  r.vertical_on_target = std::abs(r.vertical_deg) < params_.vertical_deg;
  return r;
}

bool ConvergenceMonitor::notApproaching(int frames, const ConvergenceReading& r) const {
  return frames >= params_.approach_frames && r.worstHorizontalDeg() > params_.approach_deg;
}

}  // namespace smart
