// Synthetic stereo views of a chessboard for the calibration tests: a known rig (K, D, R, T),
// random board poses both cameras see whole, the corners projected through cv::projectPoints,
// and the board rendered as an image (pinhole only, supersampled) for the detector and the CLI.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "calibration/chessboard.h"

namespace smart::test {

struct SyntheticRig {
  cv::Size size;
  cv::Matx33d K[2];
  cv::Mat D[2];   // 1x5 CV_64F
  cv::Matx33d R;  // right camera relative to the left: x_right = R x_left + T
  cv::Vec3d T;    // metres
};

// Two 640x480-class cameras 0.12 m apart, slightly different, with barrel distortion when
// distorted (else D = 0), scaled to size.
SyntheticRig typicalRig(cv::Size size, bool distorted);

// The board's pose in the left camera's frame.
struct BoardPose {
  cv::Vec3d rvec, tvec;
};

// count poses near_m to far_m away, tilted up to about 35 degrees, spread over the image, each
// with the whole board (and its outer squares) inside both images.
std::vector<BoardPose> randomBoardPoses(const SyntheticRig& rig, const ChessboardSpec& board,
                                        int count, uint32_t seed, double near_m = 0.35,
                                        double far_m = 0.9);

// The inner corners in one eye's image (0 left, 1 right), OpenCV's order.
std::vector<cv::Point2f> projectCorners(const SyntheticRig& rig, int eye, const BoardPose& pose,
                                        const ChessboardSpec& board);

// The board as one eye sees it: grey, black squares on white, 4x4 supersampled, lightly blurred,
// no lens distortion (the rig's D is ignored).
cv::Mat renderBoard(const SyntheticRig& rig, int eye, const BoardPose& pose,
                    const ChessboardSpec& board);

}  // namespace smart::test
