// Stereo calibration of two cameras from chessboard views: each camera's intrinsics (OpenCV's
// 5-parameter model), the right camera's pose relative to the left. In: corners of the board seen
// in both images of each pair. Out: StereoCalibration (OpenCV's conventions), per-view errors.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calibration/chessboard.h"
#include "camera/camera_model.h"

namespace smart {

// K and D are OpenCV's own (pixel centres at integer coordinates); the rest of SMART uses
// continuous pixel coordinates (cx_continuous = cx_opencv + 0.5), converted where it is read.
struct StereoCalibration {
  int image_width = 0, image_height = 0;
  cv::Matx33d K_left, K_right;
  cv::Mat D_left, D_right;  // 1x5 CV_64F: k1 k2 p1 p2 k3
  cv::Matx33d R;      // rotation of the right camera relative to the left, stereoCalibrate's R
  cv::Vec3d T;        // metres, stereoCalibrate's T (right camera frame): x_r = R x_l + T
  double rms_px = 0;  // stereo RMS reprojection error
  int views = 0;
  std::string created;  // ISO 8601 UTC
  std::string source;   // what it was made from, e.g. "images /path (13 of 14 pairs)"
  // Head calibration (optional, smart calibrate --head): each eye's encoder zero offset (true
  // pan = encoder + offset) and each eye's pitch offset (vertical misalignment), degrees.
  // The right camera's colours mapped to the left's, per channel (BGR): left = gain * right +
  // offset, from the board's white and black squares (exposure, white balance, black level).
  cv::Vec3d right_gain{1, 1, 1}, right_offset{0, 0, 0};
  bool has_head = false;
  double zero_offset_deg[2] = {0, 0};
  double pitch_offset_deg[2] = {0, 0};
  double baseline() const { return cv::norm(T); }
};

struct StereoCalibrationOptions {
  int min_views =
      6;  // fewer usable pairs -> SmartError saying how many were usable and the minimum
  bool fix_k3 = true;  // 5-parameter model with k3 fixed at 0 unless asked
  bool zero_tangent = false;
};

// The board's corners in both images of each usable pair (left[i] and right[i] are one pair),
// how many pairs were offered, and one line per pair that was not usable (why).
struct BoardViews {
  cv::Size image_size;
  std::vector<std::vector<cv::Point2f>> left, right;
  int offered = 0;
  std::vector<std::string> skipped;
  std::vector<std::string> names;  // optional: one name per usable pair, for the report
  // The board's white and black squares as each eye saw them, summed over the views that
  // added them (addColours): the two cameras' photometric difference, free of the scene's
  // content since both see the same squares.
  cv::Vec3d white_sum[2] = {{0, 0, 0}, {0, 0, 0}}, black_sum[2] = {{0, 0, 0}, {0, 0, 0}};
  int colour_views = 0;
  void addColours(const cv::Mat& left_bgr, const cv::Mat& right_bgr,
                  const std::vector<cv::Point2f>& left, const std::vector<cv::Point2f>& right,
                  const ChessboardSpec& board);
};

// What the calibration saw besides its result: each camera's own RMS before the stereo step and
// each view's RMS in the left and right image (stereoCalibrate's perViewErrors), pixels.
struct StereoCalibrationReport {
  double mono_rms_px[2] = {0, 0};
  std::vector<cv::Vec2d> per_view_rms_px;
};

// Calibrates each camera (cv::calibrateCamera), then both together (cv::stereoCalibrate with
// CALIB_USE_INTRINSIC_GUESS, refining every parameter). Errors: no usable pair, fewer than
// options.min_views, corners that do not match the board; created and source are left empty.
StereoCalibration calibrateStereo(const BoardViews& views, const ChessboardSpec& board,
                                  const StereoCalibrationOptions& options,
                                  StereoCalibrationReport* report = nullptr);

// The current time as ISO 8601 UTC, e.g. "2026-01-31T12:00:00Z".
std::string utcTimestamp();

// What a perfect calibration of a simulated pair would find (its true K, D, colours and head
// offsets; the eyes parallel, R = I, T = (-baseline, 0, 0)): for tests and benchmarks that need
// a calibration without making one.
StereoCalibration calibrationOfTruth(const CameraPairTruth& truth, double baseline_m);

// A pair of photographs rectified by their calibration (cv::stereoRectify, zero disparity at
// infinity): undistorted, rows made epipolar lines, one focal length; in place. Returns the
// baseline (|T|, m) and the horizontal field of view (degrees) the rectified pair has, as
// `smart stereo --calibration` and the Python module's stereo_landmarks use them. The images must
// be of the calibration's size (requireImageSize).
struct RectifiedPair {
  double baseline_m = 0;
  double hfov_deg = 0;
};
RectifiedPair rectifyPhotographPair(const StereoCalibration& c, cv::Mat& left, cv::Mat& right);

}  // namespace smart
