// Triangulation (Eqs. 8-10, Fig. 9) and sub-pixel landmark localisation.
#include "stereo/triangulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "stereo/blob_localizer.h"
#include "stereo/template_matching.h"
#include "stereo/zero_disparity.h"

namespace smart {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Lines of sight from L = (0, 0) and R = (s, 0) to a point P, as the angles a (at R) and b (at
// L) from the baseline direction.
void anglesTo(double px, double py, double s, double& a, double& b) {
  b = std::atan2(py, px);
  a = std::atan2(py, px - s);
}

TEST(Triangulation, Eq10RecoversPointsInAllThreeCasesOfFig9) {
  const double s = 0.12;
  struct Case {
    double x, y;
    int fig9;
  };
  for (const Case c :
       {Case{-0.4, 1.0, 1}, Case{0.06, 0.8, 2}, Case{0.03, 2.5, 2}, Case{0.5, 1.2, 3}}) {
    double a, b;
    anglesTo(c.x, c.y, s, a, b);
    const TopViewPoint p = triangulateTopView(a, b, s);
    ASSERT_TRUE(p.valid);
    EXPECT_NEAR(p.x, c.x, 1e-9);
    EXPECT_NEAR(p.y, c.y, 1e-9);
    EXPECT_EQ(p.fig9_case, c.fig9);
    EXPECT_NEAR(p.distance, std::hypot(c.x - s / 2, c.y), 1e-9);
  }
}

TEST(Triangulation, ParallelOrDivergingSightLinesAreInvalid) {
  EXPECT_FALSE(triangulateTopView(90 * kDeg, 90 * kDeg, 0.12).valid);
  EXPECT_FALSE(triangulateTopView(80 * kDeg, 100 * kDeg, 0.12).valid);  // diverging
}

TEST(Triangulation, LandmarkAtTheImageCentresOfVergedEyes) {
  // Eyes verged symmetrically on a point 1 m ahead of the eyes' midpoint, head at rest.
  const HeadKinematics k;
  const double half_baseline = 0.06, d = 1.0;
  const double pan = std::atan2(half_baseline, d);
  const JointVector q(0, 0, -pan, pan);
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(50 * kDeg, 320, 240);
  const StereoPoint p = triangulateLandmark(k, q, cam, {cam.cx, cam.cy}, {cam.cx, cam.cy});
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR(p.depth_m, d, 1e-9);
  EXPECT_EQ(p.top_view.fig9_case, 2);
  // In the base frame: eyes at x = 0.03, z = 0.14 above the neck.
  EXPECT_NEAR(p.base_point.x(), 0.03 + d, 1e-9);
  EXPECT_NEAR(p.base_point.y(), 0.0, 1e-9);
  EXPECT_NEAR(p.base_point.z(), 0.14, 1e-9);
}

TEST(Triangulation, PixelOffsetsUseTheExactPinholeAngle) {
  // Parallel eyes; a point 2 m ahead, 0.3 m left: pixel columns from the projection.
  const HeadKinematics k;
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(50 * kDeg, 320, 240);
  const JointVector q = JointVector::Zero();
  const Eigen::Vector3d p_base(2.03, 0.3, 0.14);
  Eigen::Vector2d uv[2];
  for (Eye e : {Eye::Left, Eye::Right})
    uv[static_cast<int>(e)] = cam.project(k.baseTcamera(e, q).inverse() * p_base);
  const StereoPoint p = triangulateLandmark(k, q, cam, uv[0], uv[1]);
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR((p.base_point - p_base).norm(), 0.0, 1e-9);
  EXPECT_NEAR(p.depth_m, std::hypot(2.0, 0.3), 1e-9);
}

TEST(TemplateMatching, FindsAShiftedTextureToATenthOfAPixel) {
  cv::Mat big(240, 320, CV_8UC3);
  cv::RNG rng(7);
  cv::Mat noise(60, 80, CV_8UC3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::resize(noise, big, big.size(), 0, 0, cv::INTER_CUBIC);  // smooth texture
  // Shift by 3.4 px right, 1.2 px down with sub-pixel resampling.
  cv::Mat shifted;
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, 3.4, 0, 1, 1.2);
  cv::warpAffine(big, shifted, m, big.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  const cv::Mat templ = centeredPatch(big, {160, 120}, 10).clone();
  cv::Mat scratch;
  const TemplateMatch match = matchTemplateNear(shifted, templ, {160, 120}, 8, 6, scratch);
  ASSERT_TRUE(match.found);
  EXPECT_GT(match.score, 0.95);
  EXPECT_NEAR(match.center.x, 163.4, 0.1);
  EXPECT_NEAR(match.center.y, 121.2, 0.1);
  EXPECT_LT(match.second_score, match.score);
}

TEST(BlobLocalizer, CentroidOfAPlainDisc) {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(200, 200, 200));
  cv::circle(img, {100, 80}, 20, cv::Scalar(20, 40, 220), cv::FILLED);
  BlobLocalizer blobs;
  const Blob b = blobs.find(img, {95, 85});
  ASSERT_TRUE(b.valid);
  EXPECT_NEAR(b.centroid.x, 100, 0.05);
  EXPECT_NEAR(b.centroid.y, 80, 0.05);
  // The background is too large to be a blob.
  EXPECT_FALSE(blobs.find(img, {300, 220}).valid);
}

// A red box face 10 px of disparity apart in the two eyes; in the right eye a nearer brown post
// covers the face's left part (an occluder one eye sees in front of it, as in scenes/occlusion).
struct CutFacePair {
  cv::Mat left{240, 320, CV_8UC3, cv::Scalar(190, 190, 190)};
  cv::Mat right{240, 320, CV_8UC3, cv::Scalar(190, 190, 190)};
  CutFacePair() {
    cv::rectangle(left, cv::Rect(140, 100, 40, 30), cv::Scalar(30, 30, 200), cv::FILLED);
    cv::rectangle(right, cv::Rect(130, 100, 40, 30), cv::Scalar(30, 30, 200), cv::FILLED);
    cv::rectangle(right, cv::Rect(110, 0, 34, 240), cv::Scalar(40, 60, 90), cv::FILLED);
  }
};

// A localizer that measures the blobs' outlines (BlobParams::cut_correspondence).
BlobParams measuringOutlines() {
  BlobParams p;
  p.cut_correspondence = true;
  return p;
}

TEST(BlobLocalizer, OutlineSidesAndWhatLiesBeyondThem) {
  const CutFacePair pair;
  BlobLocalizer blobs(measuringOutlines());
  const Blob b = blobs.find(pair.right, {160, 115});
  ASSERT_TRUE(b.valid);
  EXPECT_DOUBLE_EQ(b.side[0], 144);  // the post's edge
  EXPECT_DOUBLE_EQ(b.side[1], 169);
  EXPECT_DOUBLE_EQ(b.side[2], 100);
  EXPECT_DOUBLE_EQ(b.side[3], 129);
  EXPECT_EQ(b.beyond[0], cv::Scalar(40, 60, 90)) << "the post beyond the left side";
  EXPECT_EQ(b.beyond[1], cv::Scalar(190, 190, 190)) << "the wall beyond the right side";
}

TEST(BlobLocalizer, CorrespondingPointsOfAFaceCutInOneEye) {
  const CutFacePair pair;
  BlobLocalizer blobs(measuringOutlines());
  const std::array<Blob, 2> b = {blobs.find(pair.left, {160, 115}),
                                 blobs.find(pair.right, {160, 115})};
  ASSERT_TRUE(b[0].valid && b[1].valid);
  ASSERT_TRUE(blobsAgree(b[0], b[1])) << "the tracker takes them for one face";
  // The centroids are different points of the face: their disparity is 3 px, not 10.
  EXPECT_NEAR(b[0].centroid.x - b[1].centroid.x, 3, 0.01);
  const std::array<cv::Point2d, 2> p = correspondingBlobPoints(b);
  EXPECT_NEAR(p[0].x - p[1].x, 10, 1e-9) << "the face's own right side in both eyes";
  EXPECT_NEAR(p[1].x, 156.5, 1e-9) << "the middle of what the right eye sees of it";
  EXPECT_NEAR(p[0].y, b[0].centroid.y, 1e-9) << "same height in both: the centroids";
  EXPECT_NEAR(p[1].y, b[1].centroid.y, 1e-9);
  // What the tracker and the selector take: the centroids unless the option is on.
  EXPECT_EQ(BlobLocalizer().pointsOf(b)[0], b[0].centroid);
  EXPECT_EQ(blobs.pointsOf(b)[0], p[0]);
}

TEST(BlobLocalizer, CorrespondingPointsOfAnUncutFaceAreTheCentroids) {
  cv::Mat left(240, 320, CV_8UC3, cv::Scalar(190, 190, 190)), right = left.clone();
  cv::circle(left, {170, 120}, 20, cv::Scalar(20, 40, 220), cv::FILLED);
  cv::circle(right, {160, 121}, 20, cv::Scalar(20, 40, 220), cv::FILLED);
  BlobLocalizer blobs(measuringOutlines());
  const std::array<Blob, 2> b = {blobs.find(left, {170, 120}), blobs.find(right, {160, 121})};
  const std::array<cv::Point2d, 2> p = correspondingBlobPoints(b);
  EXPECT_EQ(p[0], b[0].centroid);
  EXPECT_EQ(p[1], b[1].centroid);
}

// A card seen at a slant: narrower in one eye, against the same wall on both sides in both.
TEST(BlobLocalizer, CorrespondingPointsOfASlantedFaceAreTheCentroids) {
  cv::Mat left(240, 320, CV_8UC3, cv::Scalar(190, 190, 190)), right = left.clone();
  cv::rectangle(left, cv::Rect(140, 100, 40, 30), cv::Scalar(30, 30, 200), cv::FILLED);
  cv::rectangle(right, cv::Rect(134, 100, 32, 30), cv::Scalar(30, 30, 200), cv::FILLED);
  BlobLocalizer blobs(measuringOutlines());
  const std::array<Blob, 2> b = {blobs.find(left, {160, 115}), blobs.find(right, {150, 115})};
  const std::array<cv::Point2d, 2> p = correspondingBlobPoints(b);
  EXPECT_EQ(p[0], b[0].centroid);
  EXPECT_EQ(p[1], b[1].centroid);
}

TEST(ZeroDisparity, RegionIsTheSurfaceAtZeroDisparity) {
  // Left and right views of a textured disc at zero disparity in front of a textured background
  // with 6 px disparity: the agreeing region around the centre is the disc.
  cv::RNG rng(3);
  cv::Mat bg_small(40, 60, CV_8UC3), fg_small(40, 60, CV_8UC3);
  rng.fill(bg_small, cv::RNG::UNIFORM, 0, 255);
  rng.fill(fg_small, cv::RNG::UNIFORM, 0, 255);
  cv::Mat bg, fg;
  cv::resize(bg_small, bg, {340, 240}, 0, 0, cv::INTER_CUBIC);
  cv::resize(fg_small, fg, {320, 240}, 0, 0, cv::INTER_CUBIC);
  cv::Mat left = bg(cv::Rect(0, 0, 320, 240)).clone(), right = bg(cv::Rect(6, 0, 320, 240)).clone();
  cv::Mat disc(240, 320, CV_8UC1, cv::Scalar(0));
  cv::circle(disc, {160, 120}, 25, cv::Scalar(255), cv::FILLED);
  fg.copyTo(left, disc);
  fg.copyTo(right, disc);
  ZeroDisparityFilter zdf;
  const ZeroDisparityRegion r = zdf.region(left, right, {160, 120}, {160, 120});
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.radius_px, 25, 3);
  EXPECT_NEAR(r.centroid.x, 160, 1);
}

}  // namespace
}  // namespace smart
