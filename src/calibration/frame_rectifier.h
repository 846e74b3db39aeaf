// FrameRectifier: a stereo frame seen through its calibration file: each eye's images undistorted
// (maps computed once) into one ideal pinhole camera with the rows levelled by the eye's pitch
// offset, the right camera's colours mapped to the left's. In: a StereoCalibration and frames of
// its size. Out: the same frames, in place, with that camera; no allocation per frame.
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>

#include "calibration/stereo_calibration.h"
#include "camera/lens_model.h"
#include "core/pinhole_camera.h"
#include "head/stereo_frame.h"

namespace smart {

class FrameRectifier {
 public:
  // Throws SmartError when the calibration is for another image size than width x height.
  FrameRectifier(const StereoCalibration& calibration, int width, int height);

  // Undistorts, levels and colour-maps both eyes' colour (bilinear) and, where present, depth and
  // segmentation (nearest); the eyes' camera becomes camera(). Buffers are swapped, not copied.
  void apply(StereoFrame& frame);

  // The camera the rectified images have: square pixels, the calibrated focal lengths' mean, the
  // principal point at the image centre.
  const PinholeCamera& camera() const { return camera_; }
  // The pixel of the raw (delivered) image that a pixel of the rectified image shows (continuous
  // coordinates): for ground truth of what was seen.
  Eigen::Vector2d rawPixel(Eye eye, double u, double v) const;
  // Each eye's encoder zero offset (rad; 0 without a head calibration) and the baseline (m).
  double zeroOffsetRad(Eye eye) const { return zero_offset_rad_[static_cast<int>(eye)]; }
  double baseline() const { return baseline_; }

 private:
  PinholeCamera camera_;
  std::array<LensModel, 2> lens_;
  std::array<Eigen::Matrix3d, 2> raw_R_level_;  // rectified (level) camera -> raw camera
  std::array<double, 2> zero_offset_rad_{};
  std::array<cv::Mat, 2> map1_, map2_, map_nearest_;
  std::array<cv::Mat, 2> rectified_, spare_depth_, spare_segmentation_;  // swapped in per frame
  cv::Mat right_lut_;  // the right camera's colours to the left's; empty: identical cameras
  double baseline_ = 0;
};

}  // namespace smart
