// LandmarkSelector on synthetic stereo pairs (parallel eyes): an object's face verified across
// its occluding contour, and a face of another colour in the slave eye rejected.
#include "stereo/landmark_selector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace smart {
namespace {

constexpr int kWidth = 320, kHeight = 240;

// A high-contrast random texture (the far background), the same in both eyes up to a shift.
cv::Mat texture(int width, int height) {
  cv::Mat grey(height, width, CV_8UC1);
  cv::RNG rng(7);
  rng.fill(grey, cv::RNG::UNIFORM, 0, 256);
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

// One eye's view: the background shifted left by background_shift px, a plain disc at disc_x.
cv::Mat view(const cv::Mat& background, int background_shift, double disc_x, cv::Scalar colour) {
  cv::Mat image = background(cv::Rect(background_shift, 0, kWidth, kHeight)).clone();
  cv::circle(image, cv::Point(static_cast<int>(disc_x), kHeight / 2), 16, colour, cv::FILLED,
             cv::LINE_8);
  return image;
}

AttendedRegion region(double x, double y) {
  AttendedRegion r;
  r.rank = 1;
  r.x = x;
  r.y = y;
  r.radius = 20;
  r.saliency = 1.0;
  r.roi = cv::Rect(static_cast<int>(x - 20), static_cast<int>(y - 20), 41, 41);
  return r;
}

struct Pair {
  std::array<cv::Mat, 2> images;
  std::array<EyeRegions, 2> regions;
};

// A plain red disc 14 px nearer in disparity than the textured background (2 px), the salient
// spot 2 px inside its right rim in both eyes, the left eye a little more salient (master).
Pair occludingContourPair(cv::Scalar right_eye_colour) {
  const cv::Mat background = texture(kWidth + 8, kHeight);
  const double left_disc = 170, right_disc = 156;
  Pair p;
  p.images = {view(background, 2, left_disc, {30, 30, 200}),
              view(background, 4, right_disc, right_eye_colour)};
  p.regions[0].regions = {region(left_disc + 14, kHeight / 2)};
  p.regions[1].regions = {region(right_disc + 14, kHeight / 2)};
  p.regions[1].regions[0].saliency = 0.9;
  return p;
}

LandmarkSelection selectIn(Pair& p) {
  LandmarkSelector selector{LandmarkParams{}};
  const HeadKinematics kinematics;
  const PinholeCamera camera = PinholeCamera::fromHorizontalFov(50 * M_PI / 180.0, kWidth, kHeight);
  return selector.select(p.images, p.regions, kinematics, JointVector::Zero(), camera);
}

// Half of every patch around the salient spot is background, which moves by another disparity
// than the disc: the patches do not correlate, the disc's plain face does match.
TEST(LandmarkSelector, PlainFaceIsVerifiedAcrossItsOccludingContour) {
  Pair p = occludingContourPair({30, 30, 200});
  const LandmarkSelection s = selectIn(p);
  ASSERT_TRUE(s.landmark.has_value()) << (s.rejected.empty() ? "" : s.rejected[0].reason);
  EXPECT_EQ(s.landmark->master, Eye::Left);
  // The disc's centroids, so its disparity (14 px), not the background's (2 px).
  EXPECT_NEAR(s.landmark->position[0].x, 170, 0.5);
  EXPECT_NEAR(s.landmark->position[1].x, 156, 0.5);
  EXPECT_NEAR(s.landmark->position[0].y, kHeight / 2, 0.5);
  EXPECT_TRUE(s.landmark->point.valid);
}

TEST(LandmarkSelector, FaceOfAnotherColourInTheSlaveEyeIsRejected) {
  Pair p = occludingContourPair({200, 60, 30});  // blue in the right eye
  const LandmarkSelection s = selectIn(p);
  EXPECT_FALSE(s.landmark.has_value());
  ASSERT_EQ(s.rejected.size(), 1u);
  EXPECT_EQ(s.rejected[0].reason, "IOR regions differ (NCC below threshold)");
}

}  // namespace
}  // namespace smart
