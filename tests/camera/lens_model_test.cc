#include "camera/lens_model.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <vector>

#include "camera/test_lenses.h"
#include "core/error.h"

namespace smart {
namespace {

using camera_test::harshLens;
using camera_test::harshWorstLens;
using camera_test::typicalLens;

std::vector<Eigen::Vector2d> pixelsOverImage(const LensModel& lens, int steps) {
  std::vector<Eigen::Vector2d> px;
  for (int i = 0; i <= steps; ++i) {
    for (int j = 0; j <= steps; ++j) {
      px.emplace_back(lens.pinhole.width * double(j) / steps,
                      lens.pinhole.height * double(i) / steps);
    }
  }
  return px;
}

void expectRoundTrip(const LensModel& lens) {
  // Distorted pixels over the whole image (border included) -> ray -> back.
  for (const Eigen::Vector2d& px : pixelsOverImage(lens, 40)) {
    const Eigen::Vector3d r = lens.ray(px.x(), px.y());
    EXPECT_LT((lens.project(r) - px).norm(), 0.01) << px.transpose();
  }
  // Ideal points whose images cover the image -> distorted -> undistorted, in ideal pixels.
  for (const Eigen::Vector2d& px : pixelsOverImage(lens, 40)) {
    const Eigen::Vector3d r = lens.ray(px.x(), px.y());
    const Eigen::Vector2d ideal(r.x(), r.y());
    const Eigen::Vector2d back = lens.undistortNormalized(lens.distortNormalized(ideal));
    EXPECT_LT((back - ideal).norm() * lens.pinhole.fx, 0.01) << px.transpose();
  }
}

TEST(CameraLensModel, DistortionRoundTripsOverTheImageTypical) { expectRoundTrip(typicalLens()); }
TEST(CameraLensModel, DistortionRoundTripsOverTheImageHarsh) { expectRoundTrip(harshLens()); }
TEST(CameraLensModel, DistortionRoundTripsOverTheImageHarshWorstDraw) {
  expectRoundTrip(harshWorstLens());
}

TEST(CameraLensModel, ZeroDistortionIsThePinhole) {
  LensModel lens;
  lens.pinhole = camera_test::nominalEye();
  EXPECT_TRUE(lens.distortion.isZero());
  const Eigen::Vector3d p(0.3, -0.2, 1.7);
  EXPECT_LT((lens.project(p) - lens.pinhole.project(p)).norm(), 1e-12);
  EXPECT_LT((lens.ray(10.5, 200.25) - lens.pinhole.ray(10.5, 200.25)).norm(), 1e-15);
}

TEST(CameraLensModel, JacobianMatchesFiniteDifferences) {
  const LensModel lens = harshLens();
  const Eigen::Vector2d xy(0.41, -0.27);
  const Eigen::Matrix2d j = lens.distortionJacobian(xy);
  const double h = 1e-6;
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector2d e = Eigen::Vector2d::Zero();
    e[k] = h;
    const Eigen::Vector2d col =
        (lens.distortNormalized(xy + e) - lens.distortNormalized(xy - e)) / (2 * h);
    EXPECT_NEAR(col.x(), j(0, k), 1e-8);
    EXPECT_NEAR(col.y(), j(1, k), 1e-8);
  }
}

TEST(CameraLensModel, ProjectAgreesWithOpenCvProjectPoints) {
  for (const LensModel& lens : {typicalLens(), harshLens(), harshWorstLens()}) {
    std::vector<cv::Point3d> points;
    for (const Eigen::Vector2d& px : pixelsOverImage(lens, 12)) {
      const Eigen::Vector3d r = lens.ray(px.x(), px.y());
      points.emplace_back(r.x() * 2.5, r.y() * 2.5, 2.5);
    }
    std::vector<cv::Point2d> projected;
    cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(lens.opencvK()),
                      lens.opencvD(), projected);
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector2d ours = lens.project({points[i].x, points[i].y, points[i].z});
      // The 0.5 px convention shift: OpenCV's pixel centres are at integers.
      EXPECT_NEAR(ours.x() - 0.5, projected[i].x, 1e-9);
      EXPECT_NEAR(ours.y() - 0.5, projected[i].y, 1e-9);
    }
  }
}

TEST(CameraLensModel, RayAgreesWithOpenCvUndistortPoints) {
  for (const LensModel& lens : {typicalLens(), harshLens()}) {
    std::vector<cv::Point2d> distorted;
    for (const Eigen::Vector2d& px : pixelsOverImage(lens, 12)) {
      distorted.emplace_back(px.x() - 0.5, px.y() - 0.5);
    }
    std::vector<cv::Point2d> normalised;
    cv::undistortPoints(distorted, normalised, cv::Mat(lens.opencvK()), lens.opencvD(),
                        cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT, 500, 0));
    for (size_t i = 0; i < distorted.size(); ++i) {
      const Eigen::Vector3d r = lens.ray(distorted[i].x + 0.5, distorted[i].y + 0.5);
      // OpenCV's fixed-point iteration, not ours: agree to well under a hundredth of a pixel.
      EXPECT_NEAR(r.x(), normalised[i].x, 1e-6) << i;
      EXPECT_NEAR(r.y(), normalised[i].y, 1e-6) << i;
    }
  }
}

TEST(CameraLensModel, OpenCvKAndDRoundTrip) {
  const LensModel lens = harshWorstLens();
  const cv::Matx33d K = lens.opencvK();
  EXPECT_DOUBLE_EQ(K(0, 2), lens.pinhole.cx - 0.5);
  EXPECT_DOUBLE_EQ(K(1, 2), lens.pinhole.cy - 0.5);
  const cv::Mat D = lens.opencvD();
  ASSERT_EQ(D.rows, 1);
  ASSERT_EQ(D.cols, 5);
  ASSERT_EQ(D.type(), CV_64F);
  EXPECT_EQ(D.at<double>(0), lens.distortion.k1);
  EXPECT_EQ(D.at<double>(2), lens.distortion.p1);
  EXPECT_EQ(D.at<double>(4), lens.distortion.k3);
  const LensModel back = LensModel::fromOpenCv(K, D, 320, 240);
  EXPECT_DOUBLE_EQ(back.pinhole.cx, lens.pinhole.cx);
  EXPECT_DOUBLE_EQ(back.pinhole.cy, lens.pinhole.cy);
  EXPECT_EQ(back.pinhole.fx, lens.pinhole.fx);
  EXPECT_EQ(back.distortion.k1, lens.distortion.k1);
  EXPECT_EQ(back.distortion.k2, lens.distortion.k2);
  EXPECT_EQ(back.distortion.p2, lens.distortion.p2);
  EXPECT_EQ(back.pinhole.width, 320);
}

TEST(CameraLensModel, FromOpenCvAcceptsFourFiveAndEightCoefficients) {
  const cv::Matx33d K(300, 0, 159.5, 0, 300, 119.5, 0, 0, 1);
  const LensModel four =
      LensModel::fromOpenCv(K, (cv::Mat_<double>(1, 4) << -0.2, 0.05, 0.001, 0.002), 320, 240);
  EXPECT_EQ(four.distortion.k3, 0);
  EXPECT_EQ(four.distortion.p2, 0.002);
  EXPECT_EQ(four.pinhole.cx, 160);
  const LensModel column =
      LensModel::fromOpenCv(K, (cv::Mat_<float>(5, 1) << -0.2f, 0, 0, 0, 0.01f), 320, 240);
  EXPECT_NEAR(column.distortion.k3, 0.01, 1e-9);
  const LensModel eight = LensModel::fromOpenCv(
      K, (cv::Mat_<double>(1, 8) << -0.2, 0.05, 0, 0, 0.01, 0, 0, 0), 320, 240);
  EXPECT_EQ(eight.distortion.k3, 0.01);
}

TEST(CameraLensModel, FromOpenCvRefusesOtherSizesNamingThem) {
  const cv::Matx33d K(300, 0, 159.5, 0, 300, 119.5, 0, 0, 1);
  try {
    LensModel::fromOpenCv(K, cv::Mat::zeros(1, 14, CV_64F), 320, 240);
    FAIL() << "1x14 accepted";
  } catch (const SmartError& e) {
    EXPECT_NE(std::string(e.what()).find("1x14"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LensModel::fromOpenCv(K, cv::Mat::zeros(1, 3, CV_64F), 320, 240), SmartError);
  EXPECT_THROW(LensModel::fromOpenCv(K, cv::Mat::zeros(2, 4, CV_64F), 320, 240), SmartError);
  try {
    LensModel::fromOpenCv(K, (cv::Mat_<double>(1, 8) << -0.2, 0.05, 0, 0, 0, 0.1, 0, 0), 320, 240);
    FAIL() << "k4 != 0 accepted";
  } catch (const SmartError& e) {
    EXPECT_NE(std::string(e.what()).find("k4"), std::string::npos) << e.what();
  }
  const cv::Matx33d skewed(300, 1, 159.5, 0, 300, 119.5, 0, 0, 1);
  EXPECT_THROW(LensModel::fromOpenCv(skewed, cv::Mat::zeros(1, 5, CV_64F), 320, 240), SmartError);
}

TEST(CameraLensModel, RequireUnfoldedAcceptsTypicalAndHarsh) {
  EXPECT_NO_THROW(requireUnfolded(typicalLens(), "camera.left.k1"));
  EXPECT_NO_THROW(requireUnfolded(harshLens(), "camera.left.k1"));
  EXPECT_NO_THROW(requireUnfolded(harshWorstLens(), "camera.left.k1"));
}

TEST(CameraLensModel, RequireUnfoldedRefusesStrongBarrelAloneNamingTheField) {
  for (double k1 : {-0.6, -0.5}) {  // -0.5 alone folds at the corners too: why k2 > 0
    LensModel lens = typicalLens();
    lens.distortion = {k1, 0, 0, 0, 0};
    try {
      requireUnfolded(lens, "camera.right.k1");
      FAIL() << "k1 " << k1 << " accepted";
    } catch (const SmartError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("camera.right.k1: ", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find("folds"), std::string::npos) << e.what();
    }
  }
}

TEST(CameraLensModel, UndistortThrowsBeyondTheFold) {
  LensModel lens = typicalLens();
  lens.distortion = {-0.6, 0, 0, 0, 0};
  // The radial map peaks at a distorted radius of 0.497: nothing maps to 0.6.
  EXPECT_THROW(lens.undistortNormalized({0.6, 0.0}), SmartError);
}

}  // namespace
}  // namespace smart
