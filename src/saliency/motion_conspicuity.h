// MotionConspicuity: the motion conspicuity map of one eye (not in the paper; docs/SALIENCY.md).
// In: each frame's image and camera orientation; out: M, what changed once self-motion is undone.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <opencv2/core.hpp>

#include "core/pinhole_camera.h"
#include "saliency/center_surround.h"
#include "saliency/gaussian_pyramid.h"
#include "saliency/saliency_params.h"

namespace smart {

// Frames kept: the newest and the ones before it, at most this many (3 MB per eye at 640 x 480).
inline constexpr int kMotionFrames = 16;

class MotionConspicuity {
 public:
  // Throws SmartError for parameters out of range (max_age_s < 2 baseline_s, weights < 0).
  explicit MotionConspicuity(const MotionParams& params = {});

  // Keeps the frame's intensity at map scale (1/4) with the pose it was taken at:
  // base_T_camera takes camera-frame points (OpenCV axes) into a frame fixed to the head's base,
  // time in seconds. A frame that is not sharp (a saccade's smear) is kept as the current
  // one but never compared with. image: CV_8UC3 BGR or CV_8UC1 of at least 16 pixels a side.
  void addFrame(const cv::Mat& image, const Eigen::Isometry3d& base_T_camera,
                const PinholeCamera& camera, double time, bool sharp = true);
  // M of the newest frame, CV_32FC1 at map scale in [0, 1], into out: the intensity of two
  // reference frames (the newest sharp ones at least baseline_s and 2 baseline_s older, at most
  // max_age_s, whose optical centre is within max_translation_m of the newest's) reprojected into
  // the newest one's view through the pure rotation between them (the eyes turn about their optical
  // centres; the neck and tilt move them, and the parallax that leaves is bounded by
  // max_translation_m), the absolute differences less min_difference and less registration_px times
  // the intensity gradient, their minimum (the double difference: where a moving object is now, not
  // where it was), CSD&N at scales 2-6 as Itti's flicker channel (its sum scaled to a maximum of 1,
  // times the strongest change's share of full_difference, at most 1). Zeros where nothing moved,
  // with no reference, or if the newest frame is not sharp. Returns the strongest change (0 without
  // a reference). Allocates nothing after the first frames at a given size.
  double compute(cv::Mat& out);
  // Whether the last compute() had its two references (a map of zeros then means no motion).
  bool compared() const { return compared_; }
  // Forgets every frame (a new scene, a reset).
  void clear();

 private:
  struct Frame {
    cv::Mat intensity;  // CV_8UC1, map scale
    Eigen::Isometry3d base_T_camera = Eigen::Isometry3d::Identity();
    PinholeCamera camera;
    double time = 0;
    bool sharp = false;
  };
  // The newest sharp frame at least age_s older than the newest and at most max_age_s, taken
  // from within max_translation_m of the newest's optical centre, or null.
  const Frame* referenceOlderThan(double age_s) const;
  // Into change: |current_ - ref reprojected into the newest frame's view|, less the floors.
  void changeSince(const Frame& ref, cv::Mat& change);

  MotionParams params_;
  std::array<Frame, kMotionFrames> frames_;
  int newest_ = -1;  // index of the newest frame in frames_, -1: none
  int count_ = 0;
  bool compared_ = false;
  cv::Mat level1_, level2_, reference_, warped_, current_, difference_, older_change_, csd_;
  cv::Mat gradient_x_, gradient_y_, warped_x_, warped_y_;
  GaussianPyramid pyramid_;
  CenterSurround csdn_;
};

}  // namespace smart
