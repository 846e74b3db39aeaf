// CSD&N: the N(.) operator promotes a map with one strong peak over a map with many equal
// ones, leaves flat maps at zero; the centre-surround difference responds to a blob.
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

}  // namespace
}  // namespace smart
