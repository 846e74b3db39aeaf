// ChessboardSpec and findChessboard: the board's text and geometry, and its corners found to a
// tenth of a pixel in a rendered, blurred, noisy image, also where the squares are small.
#include "calibration/chessboard.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "calibration/synthetic_views.h"
#include "core/error.h"

namespace smart {
namespace {

using ::testing::HasSubstr;

std::string parseError(const std::string& text, double square) {
  try {
    ChessboardSpec::parse(text, square);
  } catch (const SmartError& e) {
    return e.what();
  }
  return "";
}

TEST(ChessboardSpec, ParsesColumnsByRows) {
  const ChessboardSpec b = ChessboardSpec::parse("9x6", 0.03);
  EXPECT_EQ(b.inner_corners, cv::Size(9, 6));
  EXPECT_DOUBLE_EQ(b.square_m, 0.03);
  EXPECT_EQ(b.text(), "9x6");
  EXPECT_EQ(ChessboardSpec::parse("7X5", 0.02).inner_corners, cv::Size(7, 5));
}

TEST(ChessboardSpec, BadTextNamesTheOption) {
  for (const std::string bad : {"", "9", "9x", "x6", "9x6x2", "nine x six", "2x6", "9x-6", "9*6"})
    EXPECT_THAT(parseError(bad, 0.025), HasSubstr("--board")) << "'" << bad << "'";
  for (const double bad : {0.0, -0.01, std::nan("")})
    EXPECT_THAT(parseError("9x6", bad), HasSubstr("--square")) << bad;
}

TEST(ChessboardSpec, ObjectPointsAreRowMajorOnThePlane) {
  const ChessboardSpec b = ChessboardSpec::parse("4x3", 0.5);
  const std::vector<cv::Point3f> p = b.objectPoints();
  ASSERT_EQ(p.size(), 12u);
  EXPECT_EQ(p[0], cv::Point3f(0, 0, 0));
  EXPECT_EQ(p[1], cv::Point3f(0.5f, 0, 0));
  EXPECT_EQ(p[4], cv::Point3f(0, 0.5f, 0));
  EXPECT_EQ(p[11], cv::Point3f(1.5f, 1.0f, 0));
}

TEST(FindChessboard, CornersOfARenderedBoardWithinATenthOfAPixel) {
  const ChessboardSpec board;
  const test::SyntheticRig rig = test::typicalRig({640, 480}, false);
  // Near and far boards: the far ones' squares are ~12 px, where a fixed 23 px window fails.
  int far = 0;
  for (const test::BoardPose& pose : test::randomBoardPoses(rig, board, 8, 11)) {
    cv::Mat image = test::renderBoard(rig, 0, pose, board);
    cv::Mat noise(image.size(), CV_16S), wide;
    cv::randn(noise, 0, 3);
    image.convertTo(wide, CV_16S);
    wide += noise;
    wide.convertTo(image, CV_8U);
    const std::vector<cv::Point2f> truth = test::projectCorners(rig, 0, pose, board);
    const auto found = findChessboard(image, board);
    ASSERT_TRUE(found.has_value());
    std::vector<cv::Point2f> corners = *found;
    // The detector may start from either end of the grid; compare in the truth's order.
    if (cv::norm(corners.front() - truth.front()) > cv::norm(corners.back() - truth.front()))
      std::reverse(corners.begin(), corners.end());
    double squared = 0;
    for (size_t i = 0; i < truth.size(); ++i)
      squared += std::pow(cv::norm(corners[i] - truth[i]), 2);
    EXPECT_LT(std::sqrt(squared / truth.size()), 0.1) << "board at " << pose.tvec;
    far += pose.tvec[2] > 0.6;
  }
  EXPECT_GT(far, 0);
}

TEST(FindChessboard, NoneInABlankImageOrForAnotherBoard) {
  EXPECT_FALSE(
      findChessboard(cv::Mat(480, 640, CV_8UC3, cv::Scalar(128, 128, 128)), ChessboardSpec()));
  const test::SyntheticRig rig = test::typicalRig({640, 480}, false);
  const ChessboardSpec board;
  const cv::Mat image =
      test::renderBoard(rig, 0, test::randomBoardPoses(rig, board, 1, 5).front(), board);
  EXPECT_TRUE(findChessboard(image, board));
  EXPECT_FALSE(findChessboard(image, ChessboardSpec::parse("7x5", 0.025)));
}

}  // namespace
}  // namespace smart
