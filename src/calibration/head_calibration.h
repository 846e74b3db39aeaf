// Head calibration (smart calibrate --head): each eye's encoder zero offset and pitch offset
// (the vertical misalignment of the two cameras' rows) from views of a chessboard at known places
// in front of the head, with the eyes verging on it. In: a stereo calibration (intrinsics), the
// head's kinematics, the views. Out: the offsets, written into the calibration.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "calibration/chessboard.h"
#include "calibration/stereo_calibration.h"
#include "head/head_kinematics.h"

namespace smart {

struct HeadCalibrationView {
  Eigen::Isometry3d base_T_board;  // the board where it was put, in the head-base frame
  JointVector encoder_angles;      // as the encoders read them (rad)
  std::array<std::vector<cv::Point2f>, 2> corners;  // left, right; OpenCV's pixel convention
};

struct HeadCalibrationResult {
  double zero_offset_deg[2] = {0, 0};   // true pan = encoder + offset
  double pitch_offset_deg[2] = {0, 0};  // positive: the camera looks down
  // Spread of the per-view estimates (sample standard deviation), degrees: how well they agree.
  double zero_offset_spread_deg[2] = {0, 0};
  double pitch_offset_spread_deg[2] = {0, 0};
  int views = 0;
};

// Per eye and view: the board's pose in the camera (solvePnP on the calibrated intrinsics) gives
// the direction of the board's centre; the kinematics at the encoder angles say where it should
// be. The zero offset is the horizontal angle between the two, the pitch offset the vertical
// one (each the mean over the views). Throws SmartError for fewer than 2 views or a view whose
// corners do not match the board.
HeadCalibrationResult calibrateHead(const StereoCalibration& calibration,
                                    const HeadKinematics& kinematics, const ChessboardSpec& board,
                                    const std::vector<HeadCalibrationView>& views);

// Both eyes turned onto a point (head-base frame) by the kinematics, the neck at rest: the
// encoder angles the head calibration's views are taken at.
JointVector eyesVergedOn(const HeadKinematics& kinematics, const Eigen::Vector3d& base_point);

// The point between the two optical centres at rest, head-base frame: where the board's
// distances are measured from.
Eigen::Vector3d cyclopeanEye(const HeadKinematics& kinematics);

}  // namespace smart
