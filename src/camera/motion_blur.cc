#include "camera/motion_blur.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

#include "core/error.h"

namespace smart {

// The segment's 2L samples (spacing at most half a pixel) at the midpoints of equal pieces, each
// splatted bilinearly onto the four integer offsets around it: the kernel's integral along the
// segment is uniform, and a sub-pixel length keeps its exact extent.
void MotionBlur::buildKernel(double dx_px, double dy_px) {
  kernel_dx_ = dx_px;
  kernel_dy_ = dy_px;
  const double length = std::hypot(dx_px, dy_px);
  const int samples = std::max(2, static_cast<int>(std::ceil(2.0 * length)));
  const int g = static_cast<int>(std::ceil(0.5 * std::max(std::abs(dx_px), std::abs(dy_px)))) + 1;
  const int side = 2 * g + 1;
  grid_.assign(size_t(side) * side, 0.0);  // reuses its capacity once grown
  for (int k = 0; k < samples; ++k) {
    const double t = (k + 0.5) / samples - 0.5;
    const double x = t * dx_px, y = t * dy_px;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    const double w = 1.0 / samples;
    double* row0 = grid_.data() + size_t(y0 + g) * side + (x0 + g);
    double* row1 = row0 + side;
    row0[0] += w * (1 - fx) * (1 - fy);
    row0[1] += w * fx * (1 - fy);
    row1[0] += w * (1 - fx) * fy;
    row1[1] += w * fx * fy;
  }
  taps_.clear();
  radius_ = 0;
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      const double w = grid_[size_t(i) * side + j];
      if (w < 1e-9) continue;
      taps_.push_back({j - g, i - g, static_cast<float>(w)});
      radius_ = std::max({radius_, std::abs(i - g), std::abs(j - g)});
    }
  }
}

void MotionBlur::apply(cv::Mat& bgr, double dx_px, double dy_px) {
  require(std::isfinite(dx_px) && std::isfinite(dy_px),
          "MotionBlur::apply: the sweep (dx, dy) must be finite");
  if (std::hypot(dx_px, dy_px) < 0.5) return;
  require(bgr.type() == CV_8UC3,
          "MotionBlur::apply: the image must be CV_8UC3, got type " + std::to_string(bgr.type()));
  if (taps_.empty() || dx_px != kernel_dx_ || dy_px != kernel_dy_) buildKernel(dx_px, dy_px);
  const int r = radius_;
  require(r < bgr.cols && r < bgr.rows,
          "MotionBlur::apply: a sweep of " + std::to_string(r) + " px needs an image larger than " +
              std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows));
  cv::copyMakeBorder(bgr, padded_, r, r, r, r, cv::BORDER_REFLECT_101);

  const int n = bgr.cols * 3;
  acc_.resize(n);
  float* __restrict acc = acc_.data();
  for (int y = 0; y < bgr.rows; ++y) {
    std::fill(acc, acc + n, 0.0f);
    for (const Tap& tap : taps_) {
      const uint8_t* __restrict src = padded_.ptr<uint8_t>(y + r + tap.dy) + (r + tap.dx) * 3;
      const float w = tap.weight;
      for (int k = 0; k < n; ++k) acc[k] += w * src[k];
    }
    uint8_t* out = bgr.ptr<uint8_t>(y);
    for (int k = 0; k < n; ++k) out[k] = static_cast<uint8_t>(std::min(255.0f, acc[k] + 0.5f));
  }
}

Eigen::Vector2d motionBlurSweepPx(const PinholeCamera& camera, const Eigen::Vector3d& omega_camera,
                                  double exposure_s) {
  return {-camera.fx * omega_camera.y() * exposure_s, camera.fy * omega_camera.x() * exposure_s};
}

}  // namespace smart
