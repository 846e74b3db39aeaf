// SymmetryNetwork: responds on the axis between mirrored edges, not on one straight edge.
#include "saliency/symmetry_map.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "saliency/feature_extraction.h"
#include "saliency/gaussian_pyramid.h"

namespace smart {
namespace {

// The symmetry-axis map at level 0 of a picture (grey, [0, 1]) built on three levels; with
// figure_gate, gated by the level-0 intensity (SymmetryNetwork's figure gate).
cv::Mat symmetryOf(const cv::Mat& picture, bool figure_gate = false) {
  GaussianPyramid pyramid;
  pyramid.build(picture, 3);
  FeatureExtractor extractor;
  std::array<LevelFeatures, 3> features;
  for (int l = 0; l < 3; ++l) extractor.compute(pyramid[l], features[l], false, true);
  SymmetryNetwork network;
  cv::Mat out;
  network.compute(features[0].orientation, features[1].orientation, features[2].orientation, out,
                  figure_gate ? &features[0] : nullptr, false);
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

// The share of the plain network's response at (32, 40) that the figure gate keeps.
double gatedShareAtAxis(const cv::Mat& picture) {
  const float plain = symmetryOf(picture).at<float>(32, 40);
  EXPECT_GT(plain, 0) << "the plain network must answer on the axis";
  return symmetryOf(picture, true).at<float>(32, 40) / plain;
}

TEST(SymmetryNetwork, FigureGateKeepsABarsAxis) {
  // A dark bar on a uniform ground: its inside differs from the ground on both flanks alike.
  // The two coarser scales (edges 4 and 8 px from the axis, flanks twice as far, on the ground)
  // are kept; the finest (edges 2 px off, flanks on the bar's own edges) is not.
  cv::Mat picture(64, 128, CV_32FC1, cv::Scalar(0.5));
  cv::rectangle(picture, cv::Rect(36, 0, 8, 64), cv::Scalar(0.1), cv::FILLED);
  EXPECT_GT(gatedShareAtAxis(picture), 0.3);
}

TEST(SymmetryNetwork, FigureGateVetoesTheGapBetweenTwoObjects) {
  // A gap of ground between a dark and a bright block: mirrored edges on both sides, so the
  // plain network answers on the gap's axis; but the flanks (the two blocks) differ from each
  // other as much as the gap differs from their mean.
  cv::Mat picture(64, 128, CV_32FC1, cv::Scalar(0.5));
  cv::rectangle(picture, cv::Rect(12, 0, 24, 64), cv::Scalar(0.1), cv::FILLED);
  cv::rectangle(picture, cv::Rect(44, 0, 24, 64), cv::Scalar(0.9), cv::FILLED);
  EXPECT_LT(gatedShareAtAxis(picture), 0.1);
}

TEST(SymmetryNetwork, FigureGateVetoesMostOfATexture) {
  // Pixel noise: edges everywhere, some of them mirrored by chance; the inside of a chance
  // axis is as often like its flanks as not.
  cv::Mat picture(64, 128, CV_32FC1);
  cv::RNG rng(7);
  rng.fill(picture, cv::RNG::UNIFORM, 0.4, 0.6);
  const double plain = cv::sum(symmetryOf(picture))[0];
  const double gated = cv::sum(symmetryOf(picture, true))[0];
  ASSERT_GT(plain, 0);
  EXPECT_LT(gated, 0.3 * plain);
}

TEST(SymmetryNetwork, UniformImageGivesNoResponse) {
  const cv::Mat s = symmetryOf(cv::Mat(64, 64, CV_32FC1, cv::Scalar(0.3)));
  EXPECT_LT(cv::norm(s, cv::NORM_INF), 1e-5);
}

}  // namespace
}  // namespace smart
