// LandmarkSelector on synthetic stereo pairs (parallel eyes): an object's face verified across
// its occluding contour, a face of another colour in the slave eye rejected, and a look-alike
// within the y threshold but off the epipolar line rejected.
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

// A textured square on plain grey, 15 px of disparity; in the right eye dy px lower.
Pair texturedSquarePair(int dy) {
  const cv::Mat speckle = texture(30, 30);
  Pair p;
  for (int eye = 0; eye < 2; ++eye) {
    p.images[eye] = cv::Mat(kHeight, kWidth, CV_8UC3, cv::Scalar(128, 128, 128));
    const int x = eye == 0 ? 200 : 185, y = kHeight / 2 + (eye == 0 ? 0 : dy);
    speckle.copyTo(p.images[eye](cv::Rect(x - 15, y - 15, 30, 30)));
    p.regions[eye].regions = {region(x, y)};
  }
  p.regions[1].regions[0].saliency = 0.9;
  return p;
}

TEST(LandmarkSelector, LookAlikeOffTheEpipolarLineIsRejected) {
  Pair on_line = texturedSquarePair(0);
  const LandmarkSelection verified = selectIn(on_line);
  ASSERT_TRUE(verified.landmark.has_value())
      << (verified.rejected.empty() ? "" : verified.rejected[0].reason);
  EXPECT_NEAR(verified.landmark->position[1].x, 185, 0.5);
  // 8 rows lower: within the paper's y threshold (5 % of 240 = 12 px) and a perfect fit, but
  // with the eyes parallel at one height no point of the master's line of sight appears there.
  Pair off_line = texturedSquarePair(8);
  const LandmarkSelection s = selectIn(off_line);
  EXPECT_FALSE(s.landmark.has_value());
  ASSERT_EQ(s.rejected.size(), 1u);
  EXPECT_EQ(s.rejected[0].reason, "the match lies off the epipolar line");
}

}  // namespace
}  // namespace smart
