// SymmetryNetwork: responds on the axis between mirrored edges, not on one straight edge.
#include "saliency/symmetry_map.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "saliency/feature_extraction.h"
#include "saliency/gaussian_pyramid.h"

namespace smart {
namespace {

// The symmetry-axis map at level 0 of a picture (grey, [0, 1]) built on three levels.
cv::Mat symmetryOf(const cv::Mat& picture) {
  GaussianPyramid pyramid;
  pyramid.build(picture, 3);
  FeatureExtractor extractor;
  std::array<LevelFeatures, 3> features;
  for (int l = 0; l < 3; ++l) extractor.compute(pyramid[l], features[l], false, true);
  SymmetryNetwork network;
  cv::Mat out;
  network.compute(features[0].orientation, features[1].orientation, features[2].orientation, out);
  return out;
}

TEST(SymmetryNetwork, BarRespondsOnItsAxisMoreThanAStepEdge) {
  // A vertical dark bar 8 px wide at x = 40 and, elsewhere, one vertical step edge at x = 100.
  cv::Mat picture(64, 128, CV_32FC1, cv::Scalar(0.5));
  cv::rectangle(picture, cv::Rect(36, 0, 8, 64), cv::Scalar(0.1), cv::FILLED);
  cv::rectangle(picture, cv::Rect(100, 0, 28, 64), cv::Scalar(0.1), cv::FILLED);
  const cv::Mat s = symmetryOf(picture);
  const float on_axis = s.at<float>(32, 40);
  const float beside_bar = s.at<float>(32, 52);
  const float at_edge = s.at<float>(32, 100);
  EXPECT_GT(on_axis, 2 * beside_bar);
  EXPECT_GT(on_axis, 2 * at_edge);
}

TEST(SymmetryNetwork, UniformImageGivesNoResponse) {
  const cv::Mat s = symmetryOf(cv::Mat(64, 64, CV_32FC1, cv::Scalar(0.3)));
  EXPECT_LT(cv::norm(s, cv::NORM_INF), 1e-5);
}

}  // namespace
}  // namespace smart
