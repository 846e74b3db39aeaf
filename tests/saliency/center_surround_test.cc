// CSD&N: the N(.) operator promotes a map with one strong peak over a map with many equal
// ones, leaves flat maps at zero; the centre-surround difference responds to a blob and fades
// out at the map's borders.
#include "saliency/center_surround.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace smart {
namespace {

cv::Mat peaks(int count) {
  cv::Mat map(60, 80, CV_32FC1, cv::Scalar(0));
  for (int i = 0; i < count; ++i)
    cv::circle(map, cv::Point(8 + (i % 8) * 9, 8 + (i / 8) * 12), 2, cv::Scalar(1.0), cv::FILLED);
  cv::GaussianBlur(map, map, cv::Size(5, 5), 1.0);
  return map;
}

TEST(CenterSurround, NormalizationPromotesASinglePeak) {
  CenterSurround csdn;
  cv::Mat one = peaks(1), many = peaks(24);
  csdn.normalize(one);
  csdn.normalize(many);
  double one_max = 0, many_max = 0;
  cv::minMaxLoc(one, nullptr, &one_max);
  cv::minMaxLoc(many, nullptr, &many_max);
  EXPECT_NEAR(one_max, 1.0, 1e-5);  // no other local maxima: weight 1
  EXPECT_LT(many_max, 0.05);        // 23 other maxima as high as the global one
}

TEST(CenterSurround, FlatMapStaysZero) {
  CenterSurround csdn;
  cv::Mat flat(60, 80, CV_32FC1, cv::Scalar(0.5f * kFlatMapMaximum));
  csdn.normalize(flat);
  EXPECT_EQ(cv::countNonZero(flat), 0);
}

TEST(CenterSurround, DifferenceRespondsOnTheBlobAndAddsAtMapScale) {
  CenterSurround csdn;
  cv::Mat centre(30, 40, CV_32FC1, cv::Scalar(0.5)), surround;
  cv::circle(centre, {20, 15}, 3, cv::Scalar(1.0), cv::FILLED);
  cv::resize(centre, surround, cv::Size(10, 8), 0, 0, cv::INTER_AREA);
  cv::Mat diff;
  csdn.difference(centre, surround, diff);
  EXPECT_EQ(diff.size(), centre.size());
  EXPECT_GT(diff.at<float>(15, 20), 0.2f);
  EXPECT_LT(diff.at<float>(2, 2), 0.05f);
  cv::Mat acc(60, 80, CV_32FC1, cv::Scalar(0));
  csdn.addAtScale(diff, acc);
  cv::Point at;
  cv::minMaxLoc(acc, nullptr, nullptr, nullptr, &at);
  EXPECT_NEAR(at.x, 40, 4);  // the blob's flat top spans +-3 pixels at this scale
  EXPECT_NEAR(at.y, 30, 4);
}

TEST(CenterSurround, BordersFadeLinearlyIntoTheUntouchedInside) {
  cv::Mat map(20, 30, CV_32FC1, cv::Scalar(1.0));
  attenuateBorders(map, 3);
  EXPECT_FLOAT_EQ(map.at<float>(10, 0), 0.25f);  // outermost column: 1 / (3 + 1)
  EXPECT_FLOAT_EQ(map.at<float>(10, 1), 0.5f);
  EXPECT_FLOAT_EQ(map.at<float>(10, 2), 0.75f);
  EXPECT_FLOAT_EQ(map.at<float>(10, 3), 1.0f);    // inside: untouched
  EXPECT_FLOAT_EQ(map.at<float>(19, 15), 0.25f);  // last row
  EXPECT_FLOAT_EQ(map.at<float>(17, 15), 0.75f);
  EXPECT_FLOAT_EQ(map.at<float>(16, 15), 1.0f);
  EXPECT_FLOAT_EQ(map.at<float>(0, 29), 0.0625f);  // a corner: both ramps
  EXPECT_FLOAT_EQ(map.at<float>(10, 15), 1.0f);
  cv::Mat tiny(2, 2, CV_32FC1, cv::Scalar(1.0));
  attenuateBorders(tiny, 5);  // clamped to half the smaller side
  EXPECT_FLOAT_EQ(tiny.at<float>(0, 0), 0.25f);
}

TEST(CenterSurround, DifferenceOfAUniformTextureIsNotLargestAtTheBorder) {
  // Filters at the border see padding: without the fade, a stationary noise texture's
  // centre-surround differences are larger there than inside.
  cv::RNG rng(7);
  cv::Mat noise(120, 160, CV_32FC1), surround, diff;
  rng.fill(noise, cv::RNG::NORMAL, 0.5, 0.2);
  cv::GaussianBlur(noise, noise, cv::Size(5, 5), 1.0);
  cv::resize(noise, surround, cv::Size(40, 30), 0, 0, cv::INTER_AREA);
  CenterSurround().difference(noise, surround, diff);
  const int b = 6;  // kBorderFraction of 160
  const cv::Rect inside(b, b, diff.cols - 2 * b, diff.rows - 2 * b);
  cv::Mat border_mask(diff.size(), CV_8U, cv::Scalar(255));
  border_mask(inside).setTo(0);
  EXPECT_LT(cv::mean(diff, border_mask)[0], cv::mean(diff(inside))[0]);
}

}  // namespace
}  // namespace smart
