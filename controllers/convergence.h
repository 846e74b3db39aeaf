// ConvergenceMonitor: whether both eyes are on the aimed point (paper section 3: vergence turns
// both eyes onto the landmark until its disparity is zero). In: the aimed point in each image,
// the joint velocities, per control frame. Out: each eye's angular error and the verdict.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "controllers/vergence_params.h"
#include "core/pinhole_camera.h"
#include "head/head_joints.h"

namespace smart {

// True when the last `frames` errors (degrees, newest last) are all smaller than one pixel
// (`pixel_deg`) and lie on both sides of zero: the eye has been on either side of its landmark
// within the image's resolution, and the measured position cannot tell it closer.
bool huntsAcrossZero(std::span<const double> errors_deg, int frames, double pixel_deg);

struct ConvergenceReading {
  double horizontal_deg[2] = {0, 0};  // left, right: the aimed point's angle off the axis
  double vertical_deg = 0;            // the master's
  bool on_target[2] = {false, false};
  bool vertical_on_target = false;  // the master's vertical error
  bool settled = false;  // the eyes and the neck pan have stopped (a hunting eye need not)
  // On target in both eyes, the master vertically too, and settled.
  bool converged() const;
  double worstHorizontalDeg() const;
};

class ConvergenceMonitor {
 public:
  ConvergenceMonitor(const ConvergenceParams& params, double control_period_s)
      : params_(params), control_period_s_(control_period_s) {}

  // Forgets the errors seen so far: a landmark was chosen or the aim moved.
  void restart();
  // One frame's reading; the horizontal errors join the history hunting is judged on.
  ConvergenceReading update(const PinholeCamera& camera, const cv::Point2d (&position)[2],
                            Eye master, const JointVector& velocities);
  // Given up for not approaching: after approach_frames frames still more than approach_deg off.
  bool notApproaching(int frames, const ConvergenceReading& r) const;
  bool outOfFrames(int frames) const { return frames >= params_.max_frames; }

 private:
  ConvergenceParams params_;
  double control_period_s_;
  // Each eye's horizontal errors (degrees) since the last restart, newest last.
  std::array<std::vector<double>, 2> history_;
};

}  // namespace smart
