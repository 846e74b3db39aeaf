#include "camera/motion_blur.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace smart {
namespace {

cv::Mat verticalLine(int column, int value) {
  cv::Mat img(120, 160, CV_8UC3, cv::Scalar::all(0));
  img.col(column).setTo(cv::Scalar::all(value));
  return img;
}

// Sum, centroid and spread (standard deviation) of one row's green channel.
void rowProfile(const cv::Mat& img, int row, double& sum, double& centre, double& spread) {
  sum = 0;
  double m1 = 0, m2 = 0;
  for (int j = 0; j < img.cols; ++j) {
    const double v = img.at<cv::Vec3b>(row, j)[1];
    sum += v;
    m1 += v * j;
    m2 += v * j * j;
  }
  centre = m1 / sum;
  spread = std::sqrt(m2 / sum - centre * centre);
}

TEST(CameraMotionBlur, OnePixelLineSpreadsOverTheSweep) {
  MotionBlur blur;
  cv::Mat img = verticalLine(80, 250);
  const double mean_before = cv::mean(img)[1];
  blur.apply(img, 10.0, 0.0);
  double sum, centre, spread;
  rowProfile(img, 60, sum, centre, spread);
  int lit = 0;
  for (int j = 0; j < img.cols; ++j) lit += img.at<cv::Vec3b>(60, j)[1] > 0;
  EXPECT_GE(lit, 10);
  EXPECT_LE(lit, 11);
  EXPECT_NEAR(centre, 80.0, 0.05);
  // A box of width 10 has a standard deviation of 10 / sqrt(12) = 2.89.
  EXPECT_NEAR(spread, 10.0 / std::sqrt(12.0), 0.15);
  EXPECT_NEAR(cv::mean(img)[1], mean_before, 0.02 * mean_before);
  // Every row alike: the line is vertical.
  EXPECT_EQ(cv::norm(img.row(0), img.row(119), cv::NORM_INF), 0);
}

TEST(CameraMotionBlur, DiagonalSweepConservesTheMean) {
  MotionBlur blur;
  cv::Mat img(120, 160, CV_8UC3, cv::Scalar::all(0));
  cv::rectangle(img, cv::Rect(60, 40, 20, 30), cv::Scalar(200, 100, 50), cv::FILLED);
  const cv::Scalar before = cv::mean(img);
  blur.apply(img, 6.0, -8.0);
  const cv::Scalar after = cv::mean(img);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(after[c], before[c], 0.01 * before[c]);
  // Weights sum to one, and the kernel spans the 10 px segment.
  double total = 0;
  int max_dx = 0, max_dy = 0;
  for (const auto& t : blur.taps()) {
    total += t.weight;
    max_dx = std::max(max_dx, std::abs(t.dx));
    max_dy = std::max(max_dy, std::abs(t.dy));
  }
  EXPECT_NEAR(total, 1.0, 1e-5);
  EXPECT_EQ(max_dx, 3);
  EXPECT_EQ(max_dy, 4);
}

TEST(CameraMotionBlur, NoOpBelowHalfAPixel) {
  MotionBlur blur;
  cv::Mat img(120, 160, CV_8UC3);
  cv::randu(img, 0, 256);
  const cv::Mat before = img.clone();
  blur.apply(img, 0.2, 0.0);
  blur.apply(img, 0.3, -0.35);
  EXPECT_EQ(cv::norm(img, before, cv::NORM_INF), 0);
}

TEST(CameraMotionBlur, FlatImageStaysFlatAndBuffersAreReused) {
  MotionBlur blur;
  cv::Mat img(120, 160, CV_8UC3, cv::Scalar(10, 128, 255));
  const uint8_t* data = img.data;
  for (double dx : {3.7, -12.2, 3.7}) {
    blur.apply(img, dx, 0.5 * dx);
    EXPECT_EQ(img.data, data);
    EXPECT_EQ(cv::norm(img, cv::Mat(120, 160, CV_8UC3, cv::Scalar(10, 128, 255)), cv::NORM_INF), 0);
  }
}

TEST(CameraMotionBlur, SweepIsHowFarAFixedPointMovesDuringTheExposure) {
  const PinholeCamera c = PinholeCamera::fromHorizontalFov(50.0 * M_PI / 180.0, 320, 240);
  const Eigen::Vector3d omega(0.3, -0.5, 0.0);  // rad/s, camera frame
  const double t = 0.01;
  const Eigen::Vector2d sweep = motionBlurSweepPx(c, omega, t);
  // A point on the axis, seen from the camera turned by omega t (R_world_camera = exp(omega t)).
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(omega.norm() * t, omega.normalized()).toRotationMatrix();
  const Eigen::Vector3d p_after = r.transpose() * Eigen::Vector3d(0, 0, 1);
  const Eigen::Vector2d moved = c.project(p_after) - c.project({0, 0, 1});
  EXPECT_NEAR(sweep.x(), moved.x(), 1e-3);
  EXPECT_NEAR(sweep.y(), moved.y(), 1e-3);
  EXPECT_GT(sweep.x(), 0);  // turning left (wy < 0) sweeps the scene to the right
}

}  // namespace
}  // namespace smart
