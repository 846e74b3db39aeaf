// calibrateStereo on views projected through a known rig: the intrinsics, the baseline and a
// small RMS come back; too few usable pairs and no pair at all are refused with the numbers.
#include "calibration/stereo_calibration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "calibration/synthetic_views.h"
#include "core/error.h"

namespace smart {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// Corners of count random poses in both eyes, with Gaussian noise of sigma pixels.
BoardViews projectedViews(const test::SyntheticRig& rig, const ChessboardSpec& board, int count,
                          double sigma, uint32_t seed) {
  BoardViews views;
  views.image_size = rig.size;
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0, static_cast<float>(sigma));
  for (const test::BoardPose& pose : test::randomBoardPoses(rig, board, count, seed)) {
    std::vector<cv::Point2f> eyes[2];
    for (int e = 0; e < 2; ++e) {
      eyes[e] = test::projectCorners(rig, e, pose, board);
      for (cv::Point2f& p : eyes[e]) p += cv::Point2f(noise(rng), noise(rng));
    }
    views.left.push_back(eyes[0]);
    views.right.push_back(eyes[1]);
    ++views.offered;
  }
  return views;
}

std::string calibrationError(const BoardViews& views, const StereoCalibrationOptions& options) {
  try {
    calibrateStereo(views, ChessboardSpec(), options);
  } catch (const SmartError& e) {
    return e.what();
  }
  return "";
}

TEST(CalibrateStereo, RecoversAKnownRigFromNoisyCorners) {
  const ChessboardSpec board;
  const test::SyntheticRig rig = test::typicalRig({640, 480}, true);
  const BoardViews views = projectedViews(rig, board, 15, 0.1, 7);
  StereoCalibrationReport report;
  const StereoCalibration c = calibrateStereo(views, board, StereoCalibrationOptions(), &report);
  EXPECT_EQ(c.image_width, 640);
  EXPECT_EQ(c.image_height, 480);
  EXPECT_EQ(c.views, 15);
  const cv::Matx33d* K[2] = {&c.K_left, &c.K_right};
  for (int e = 0; e < 2; ++e) {
    SCOPED_TRACE(e == 0 ? "left" : "right");
    EXPECT_NEAR((*K[e])(0, 0), rig.K[e](0, 0), 0.005 * rig.K[e](0, 0));
    EXPECT_NEAR((*K[e])(1, 1), rig.K[e](1, 1), 0.005 * rig.K[e](1, 1));
    EXPECT_NEAR((*K[e])(0, 2), rig.K[e](0, 2), 1.0);
    EXPECT_NEAR((*K[e])(1, 2), rig.K[e](1, 2), 1.0);
  }
  EXPECT_NEAR(c.baseline(), cv::norm(rig.T), 0.01 * cv::norm(rig.T));
  EXPECT_LT(cv::norm(c.R - rig.R, cv::NORM_INF), 2e-3);
  EXPECT_LT(c.rms_px, 0.3);
  EXPECT_EQ(c.D_left.size(), cv::Size(5, 1));
  EXPECT_EQ(c.D_left.type(), CV_64F);
  EXPECT_EQ(c.D_left.at<double>(4), 0.0);  // k3 fixed unless asked
  EXPECT_NEAR(c.D_left.at<double>(0), rig.D[0].at<double>(0), 0.02);
  ASSERT_EQ(report.per_view_rms_px.size(), 15u);
  for (const cv::Vec2d& v : report.per_view_rms_px) EXPECT_LT(std::max(v[0], v[1]), 0.3);
  EXPECT_GT(report.mono_rms_px[0], 0);
}

TEST(CalibrateStereo, ZeroTangentKeepsP1P2AtZero) {
  StereoCalibrationOptions options;
  options.zero_tangent = true;
  const ChessboardSpec board;
  const StereoCalibration c = calibrateStereo(
      projectedViews(test::typicalRig({640, 480}, false), board, 10, 0.1, 3), board, options);
  EXPECT_EQ(c.D_left.at<double>(2), 0.0);
  EXPECT_EQ(c.D_right.at<double>(3), 0.0);
}

TEST(CalibrateStereo, FewerThanMinViewsSaysHowManyAndTheMinimum) {
  BoardViews views =
      projectedViews(test::typicalRig({640, 480}, true), ChessboardSpec(), 3, 0.1, 1);
  views.offered = 5;
  views.skipped = {"a: board not found in the left image", "b: board not found in the right image"};
  EXPECT_THAT(calibrationError(views, StereoCalibrationOptions()),
              AllOf(HasSubstr("only 3 of 5 pairs"), HasSubstr("at least 6")));
}

TEST(CalibrateStereo, NoUsablePairIsRefused) {
  BoardViews views;
  views.image_size = cv::Size(640, 480);
  views.offered = 4;
  EXPECT_THAT(calibrationError(views, StereoCalibrationOptions()),
              AllOf(HasSubstr("9x6 board"), HasSubstr("none of the 4 pairs")));
}

TEST(CalibrateStereo, CornersThatAreNotTheBoardAreRefused) {
  BoardViews views =
      projectedViews(test::typicalRig({640, 480}, true), ChessboardSpec(), 6, 0.1, 2);
  views.right[4].pop_back();
  EXPECT_THAT(calibrationError(views, StereoCalibrationOptions()),
              AllOf(HasSubstr("view 5"), HasSubstr("53 corners")));
}

}  // namespace
}  // namespace smart
