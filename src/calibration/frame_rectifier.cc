#include "calibration/frame_rectifier.h"

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace smart {
namespace {

// Rotation about the camera's x axis (right) by a: OpenCV's frame, y down, z forward.
Eigen::Matrix3d rotationAboutX(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

}  // namespace

FrameRectifier::FrameRectifier(const StereoCalibration& c, int width, int height) {
  require(c.image_width == width && c.image_height == height,
          "calibration: made for " + std::to_string(c.image_width) + "x" +
              std::to_string(c.image_height) + " images, the cameras deliver " +
              std::to_string(width) + "x" + std::to_string(height));
  lens_[0] = LensModel::fromOpenCv(c.K_left, c.D_left, width, height);
  lens_[1] = LensModel::fromOpenCv(c.K_right, c.D_right, width, height);
  // One ideal camera for both eyes: the calibrated focal lengths' mean, square pixels, the
  // principal point at the centre (continuous convention: W/2, H/2).
  const double f = 0.25 * (lens_[0].pinhole.fx + lens_[0].pinhole.fy + lens_[1].pinhole.fx +
                           lens_[1].pinhole.fy);
  camera_.width = width;
  camera_.height = height;
  camera_.fx = camera_.fy = f;
  camera_.cx = 0.5 * width;
  camera_.cy = 0.5 * height;
  const cv::Matx33d new_k(f, 0, camera_.cx - 0.5, 0, f, camera_.cy - 0.5, 0, 0, 1);
  for (int e = 0; e < 2; ++e) {
    // A camera pitched down by psi sees the level world rotated: the rectified image is that
    // camera turned back up, so both eyes' rows are level (and parallel).
    const double pitch = c.has_head ? c.pitch_offset_deg[e] * M_PI / 180 : 0.0;
    zero_offset_rad_[e] = c.has_head ? c.zero_offset_deg[e] * M_PI / 180 : 0.0;
    raw_R_level_[e] = rotationAboutX(pitch);
    const Eigen::Matrix3d level_R_raw = raw_R_level_[e].transpose();
    cv::Matx33d r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = level_R_raw(i, j);
    cv::Mat map_xy;
    cv::initUndistortRectifyMap(lens_[e].opencvK(), lens_[e].opencvD(), r, new_k,
                                cv::Size(width, height), CV_32FC2, map_xy, cv::noArray());
    // Fixed point for bilinear colour; rounded for nearest (the fixed map's integer part alone
    // would truncate, moving labels half a pixel up and left).
    cv::convertMaps(map_xy, cv::noArray(), map1_[e], map2_[e], CV_16SC2, false);
    cv::convertMaps(map_xy, cv::noArray(), map_nearest_[e], cv::noArray(), CV_16SC2, true);
  }
  baseline_ = c.baseline();
  // The right camera's colours as the left's: a table per channel, applied once per frame.
  if (c.right_gain != cv::Vec3d(1, 1, 1) || c.right_offset != cv::Vec3d(0, 0, 0)) {
    right_lut_.create(1, 256, CV_8UC3);
    auto* t = right_lut_.ptr<cv::Vec3b>(0);
    for (int i = 0; i < 256; ++i)
      for (int ch = 0; ch < 3; ++ch)
        t[i][ch] = cv::saturate_cast<uchar>(c.right_gain[ch] * i + c.right_offset[ch]);
  }
}

void FrameRectifier::apply(StereoFrame& frame) {
  for (int e = 0; e < 2; ++e) {
    EyeImage& eye = frame.eye(static_cast<Eye>(e));
    // Into the spare buffer, then swapped in: the raw buffer becomes the next spare, so whoever
    // delivers the frame keeps writing into buffers it owns and nothing is allocated per frame.
    cv::remap(eye.color, rectified_[e], map1_[e], map2_[e], cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::swap(eye.color, rectified_[e]);
    if (e == 1 && !right_lut_.empty()) cv::LUT(eye.color, right_lut_, eye.color);
    eye.camera = camera_;
    // Depth and segmentation (the simulator's, for evaluations) follow the same pixels.
    if (!eye.depth.empty()) {
      cv::remap(eye.depth, spare_depth_[e], map_nearest_[e], cv::noArray(), cv::INTER_NEAREST);
      cv::swap(eye.depth, spare_depth_[e]);
    }
    if (!eye.segmentation.empty()) {
      cv::remap(eye.segmentation, spare_segmentation_[e], map_nearest_[e], cv::noArray(),
                cv::INTER_NEAREST);
      cv::swap(eye.segmentation, spare_segmentation_[e]);
    }
  }
}

Eigen::Vector2d FrameRectifier::rawPixel(Eye eye, double u, double v) const {
  const int e = static_cast<int>(eye);
  return lens_[e].project(raw_R_level_[e] * camera_.ray(u, v));
}

}  // namespace smart
