// MotionBlur: the blur of the camera's rotation during the exposure, when the scene sweeps
// (dx, dy) pixels across the sensor; BGR 8-bit in, the same image blurred in place out.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "core/pinhole_camera.h"

namespace smart {

class MotionBlur {
 public:
  // Averages the image along the segment of length |(dx, dy)| centred on each pixel (a line
  // kernel: 2 |(dx, dy)| samples, each splatted bilinearly onto integer taps), in place, with
  // the border reflected (BORDER_REFLECT_101); a no-op below 0.5 px. The kernel is rebuilt only
  // when (dx, dy) changes, in reused buffers, as are the padded copy and the row accumulator.
  void apply(cv::Mat& bgr, double dx_px, double dy_px);

  // Taps of the current kernel (offset in pixels, weight; the weights sum to 1), for tests.
  struct Tap {
    int dx = 0, dy = 0;
    float weight = 0;
  };
  const std::vector<Tap>& taps() const { return taps_; }

 private:
  void buildKernel(double dx_px, double dy_px);

  double kernel_dx_ = 0, kernel_dy_ = 0;
  int radius_ = 0;
  std::vector<Tap> taps_;
  std::vector<double> grid_;  // the kernel before its zero taps are dropped
  cv::Mat padded_;            // the image with a radius_ border, CV_8UC3
  std::vector<float> acc_;    // one output row, width * 3
};

// The sweep (dx, dy) in pixels at the image centre while the camera turns at omega_camera (rad/s,
// in the camera frame: x right, y down, z forward) for exposure_s: a fixed point moves by
// (-fx wy, +fy wx) T (turning right, +wy, moves the scene left). Roll (wz) blurs around the
// centre, which a line kernel cannot model, and is left out.
Eigen::Vector2d motionBlurSweepPx(const PinholeCamera& camera, const Eigen::Vector3d& omega_camera,
                                  double exposure_s);

}  // namespace smart
