#include "camera/distortion_remap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "camera/test_lenses.h"
#include "core/error.h"

namespace smart {
namespace {

using camera_test::harshWorstLens;
using camera_test::typicalLens;

constexpr int kBuffer = 2048;  // an offscreen buffer no test lens fills

TEST(CameraDistortionRemap, WideRenderIsASquarePixelCentredPinhole) {
  const DistortionRemap remap(typicalLens(), kBuffer, kBuffer);
  const WideRender& w = remap.wide();
  EXPECT_EQ(w.camera.fx, w.camera.fy);
  EXPECT_EQ(w.camera.fx, std::max(typicalLens().pinhole.fx, typicalLens().pinhole.fy));
  EXPECT_EQ(w.camera.width % 2, 0);
  EXPECT_EQ(w.camera.height % 2, 0);
  EXPECT_EQ(w.camera.cx, 0.5 * w.camera.width);
  EXPECT_EQ(w.camera.cy, 0.5 * w.camera.height);
  EXPECT_NEAR(w.fovy_rad, 2 * std::atan(0.5 * w.camera.height / w.camera.fy), 1e-15);
  // Barrel distortion: the ideal rays the image needs are wider than the lens's own pinhole.
  EXPECT_GT(w.camera.width, 320);
  EXPECT_GT(w.camera.height, 240);
}

TEST(CameraDistortionRemap, WideRenderCoversTheCornerRays) {
  for (const LensModel& lens : {typicalLens(), harshWorstLens()}) {
    const DistortionRemap remap(lens, kBuffer, kBuffer);
    const PinholeCamera& wide = remap.wide().camera;
    for (double u : {0.0, 320.0}) {
      for (double v : {0.0, 240.0}) {
        const Eigen::Vector2d p = remap.widePixelOf(u, v);
        EXPECT_GE(p.x(), 2.0 - 1e-9) << u << "," << v;
        EXPECT_LE(p.x(), wide.width - 2.0 + 1e-9) << u << "," << v;
        EXPECT_GE(p.y(), 2.0 - 1e-9) << u << "," << v;
        EXPECT_LE(p.y(), wide.height - 2.0 + 1e-9) << u << "," << v;
        // The same ray: the wide pinhole's ray through that pixel is the lens's.
        const Eigen::Vector3d a = wide.ray(p.x(), p.y()), b = lens.ray(u, v);
        EXPECT_LT((a - b).norm(), 1e-12);
      }
    }
  }
}

TEST(CameraDistortionRemap, TooSmallBufferThrowsNamingBothSizes) {
  const DistortionRemap fits(typicalLens(), kBuffer, kBuffer);
  const std::string wide =
      std::to_string(fits.wide().camera.width) + "x" + std::to_string(fits.wide().camera.height);
  try {
    DistortionRemap remap(typicalLens(), 320, 240);
    FAIL() << "accepted a 320x240 buffer";
  } catch (const SmartError& e) {
    EXPECT_NE(std::string(e.what()).find("320x240"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(wide), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(
      DistortionRemap(typicalLens(), fits.wide().camera.width, fits.wide().camera.height));
}

TEST(CameraDistortionRemap, IdealLensCopiesTheCentre) {
  LensModel lens;
  lens.pinhole = camera_test::nominalEye();
  const DistortionRemap remap(lens, kBuffer, kBuffer);
  EXPECT_EQ(remap.wide().camera.width, 324);
  EXPECT_EQ(remap.wide().camera.height, 244);
  cv::Mat wide(244, 324, CV_8UC3);
  cv::randu(wide, 0, 256);
  cv::Mat out;
  remap.remapColor(wide, out);
  ASSERT_EQ(out.size(), cv::Size(320, 240));
  EXPECT_EQ(cv::norm(out, wide(cv::Rect(2, 2, 320, 240)), cv::NORM_INF), 0);
}

// The centroid column of a bright, roughly vertical line in each row of [row0, row1), searched
// within +-8 px of a guess; rows where it is not found are skipped.
template <class Guess>
std::vector<cv::Point2d> lineCentres(const cv::Mat& grey, Guess guess, int row0, int row1) {
  std::vector<cv::Point2d> pts;
  for (int i = row0; i < row1; ++i) {
    const int c = static_cast<int>(std::lround(guess(i + 0.5)));
    double sum = 0, moment = 0;
    for (int j = std::max(0, c - 8); j <= std::min(grey.cols - 1, c + 8); ++j) {
      const double v = grey.at<uint8_t>(i, j);
      sum += v;
      moment += v * (j + 0.5);
    }
    if (sum > 200) pts.emplace_back(moment / sum, i + 0.5);
  }
  return pts;
}

// Largest distance of the points from their least-squares line u = a v + b.
double maxLineResidual(const std::vector<cv::Point2d>& pts) {
  double sv = 0, su = 0, svv = 0, suv = 0;
  for (const auto& p : pts) {
    sv += p.y;
    su += p.x;
    svv += p.y * p.y;
    suv += p.x * p.y;
  }
  const double n = pts.size();
  const double a = (n * suv - sv * su) / (n * svv - sv * sv);
  const double b = (su - a * sv) / n;
  double worst = 0;
  for (const auto& p : pts)
    worst = std::max(worst, std::abs(p.x - (a * p.y + b)) / std::hypot(1, a));
  return worst;
}

// The column of the vertical ideal line X/Z = x_ideal in a row of the distorted image.
double distortedColumn(const LensModel& lens, double x_ideal, double row) {
  const PinholeCamera& c = lens.pinhole;
  const double yd = (row - c.cy) / c.fy;
  double y = yd;  // the line's ideal point on that row, by fixed-point steps
  for (int k = 0; k < 50; ++k) y += yd - lens.distortNormalized({x_ideal, y}).y();
  return c.cx + c.fx * lens.distortNormalized({x_ideal, y}).x();
}

TEST(CameraDistortionRemap, StraightLinesComeBackStraightThroughCvUndistort) {
  const LensModel lens = typicalLens();
  const DistortionRemap remap(lens, kBuffer, kBuffer);
  const PinholeCamera& wide = remap.wide().camera;
  // Vertical lines in the wide render's ideal image, near both sides of the distorted image and
  // through its centre (ideal x = X/Z).
  const std::vector<double> xs = {-0.44, -0.30, 0.0, 0.30, 0.44};
  cv::Mat wide_img(wide.height, wide.width, CV_8UC3, cv::Scalar::all(0));
  constexpr int kShift = 4;  // cv::line's sub-pixel bits
  for (double x : xs) {
    // OpenCV's drawing coordinates have pixel centres at integers: continuous - 0.5.
    const double u = wide.cx + wide.fx * x - 0.5;
    cv::line(wide_img, cv::Point(std::lround(u * 16), 0),
             cv::Point(std::lround(u * 16), (wide.height - 1) * 16), cv::Scalar::all(255), 2,
             cv::LINE_AA, kShift);
  }
  cv::Mat distorted, undistorted, grey_d, grey_u;
  remap.remapColor(wide_img, distorted);
  cv::undistort(distorted, undistorted, cv::Mat(lens.opencvK()), lens.opencvD());
  cv::cvtColor(distorted, grey_d, cv::COLOR_BGR2GRAY);
  cv::cvtColor(undistorted, grey_u, cv::COLOR_BGR2GRAY);

  for (double x : xs) {
    // Rows well inside the undistorted image (cv::undistort leaves its border black).
    const double ideal_column = lens.pinhole.cx + lens.pinhole.fx * x;
    const auto pts_after = lineCentres(
        grey_u, [&](double) { return ideal_column; }, 20, 220);
    const auto pts_before = lineCentres(
        grey_d, [&](double row) { return distortedColumn(lens, x, row); }, 0, 240);
    ASSERT_GT(pts_after.size(), 150u) << x;
    ASSERT_GT(pts_before.size(), 200u) << x;
    const double straight = maxLineResidual(pts_after);
    const double curved = maxLineResidual(pts_before);
    EXPECT_LT(straight, 0.3) << "line x " << x;
    if (std::abs(x) > 0.4) {
      EXPECT_GT(curved, 2.0) << "line x " << x;
    }
    if (x == 0.0) {  // the centre line stays straight (up to the tangential terms)
      EXPECT_LT(curved, 0.3);
    }
  }
}

TEST(CameraDistortionRemap, NearestKeepsValuesAndPicksTheRoundedPixel) {
  const LensModel lens = harshWorstLens();
  const DistortionRemap remap(lens, kBuffer, kBuffer);
  const PinholeCamera& wide = remap.wide().camera;
  cv::Mat depth(wide.height, wide.width, CV_32F), labels(wide.height, wide.width, CV_16U);
  for (int i = 0; i < wide.height; ++i) {
    for (int j = 0; j < wide.width; ++j) {
      depth.at<float>(i, j) = static_cast<float>(i * 10000 + j);  // identifies the pixel
      labels.at<uint16_t>(i, j) = ((i / 7 + j / 5) % 2) ? 3 : 17;
    }
  }
  cv::Mat d_out, l_out;
  remap.remapNearest(depth, d_out);
  remap.remapNearest(labels, l_out);
  ASSERT_EQ(d_out.type(), CV_32F);
  ASSERT_EQ(l_out.type(), CV_16U);
  ASSERT_EQ(d_out.size(), cv::Size(320, 240));
  int checked = 0;
  for (int i = 0; i < 240; i += 7) {
    for (int j = 0; j < 320; j += 11) {
      const uint16_t l = l_out.at<uint16_t>(i, j);
      EXPECT_TRUE(l == 3 || l == 17);
      const Eigen::Vector2d w = remap.widePixelOf(j + 0.5, i + 0.5);
      const float v = d_out.at<float>(i, j);
      const int wi = static_cast<int>(v) / 10000, wj = static_cast<int>(v) % 10000;
      // The pixel whose square contains the exact wide point (1/32 px of map rounding aside).
      EXPECT_LE(std::abs(wj + 0.5 - w.x()), 0.5 + 1.0 / 32) << i << "," << j;
      EXPECT_LE(std::abs(wi + 0.5 - w.y()), 0.5 + 1.0 / 32) << i << "," << j;
      ++checked;
    }
  }
  EXPECT_GT(checked, 900);
}

TEST(CameraDistortionRemap, RefusesWrongInputNamingTheSize) {
  const DistortionRemap remap(typicalLens(), kBuffer, kBuffer);
  cv::Mat out;
  try {
    remap.remapColor(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0)), out);
    FAIL();
  } catch (const SmartError& e) {
    EXPECT_NE(std::string(e.what()).find("got 320x240"), std::string::npos) << e.what();
  }
  const PinholeCamera& w = remap.wide().camera;
  EXPECT_THROW(remap.remapNearest(cv::Mat(w.height, w.width, CV_8UC1), out), SmartError);
}

}  // namespace
}  // namespace smart
