// HeadView without a window or GL: the panels' layout, the landmark triangulated in the world
// for the scene view, fixations kept until a reset, and the attended place.
#include "viewer/head_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "stereo/landmark_selector.h"

namespace smart {
namespace {

// Two eyes 0.12 m apart on the world's y axis, both looking along +x (OpenCV camera frame:
// z forward = world x, x right = world -y, y down = world -z).
StereoFrame eyesLookingAlongX() {
  StereoFrame f;
  Eigen::Matrix3d r;
  r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  for (int e = 0; e < 2; ++e) {
    EyeImage& eye = f.eye(static_cast<Eye>(e));
    eye.color = cv::Mat(240, 320, CV_8UC3, cv::Scalar(40 + 100 * e, 80, 120));
    eye.camera = PinholeCamera::fromHorizontalFov(50 * M_PI / 180, 320, 240);
    eye.world_T_camera = Eigen::Isometry3d::Identity();
    eye.world_T_camera.linear() = r;
    eye.world_T_camera.translation() = Eigen::Vector3d(0, e == 0 ? 0.06 : -0.06, 1.2);
  }
  return f;
}

// Where the world point p is in each eye (index pixels).
void project(const StereoFrame& f, const Eigen::Vector3d& p, cv::Point2d out[2]) {
  for (int e = 0; e < 2; ++e) {
    const EyeImage& eye = f.eye(static_cast<Eye>(e));
    out[e] = toIndexPixel(eye.camera.project(eye.world_T_camera.inverse() * p));
  }
}

TEST(HeadView, TriangulatesTheLandmarkAndKeepsFixationsUntilReset) {
  const StereoFrame f = eyesLookingAlongX();
  const Eigen::Vector3d target(0.9, 0.05, 1.15);
  HeadView view(true);
  FrameView v;
  v.images = &f;
  v.tracking = true;
  v.master = Eye::Right;
  v.depth_m = 0.9;
  project(f, target, v.landmark);
  view.onFrame(v);
  ASSERT_TRUE(view.gaze().have_estimate);
  EXPECT_LT((view.gaze().estimate - target).norm(), 1e-6);
  EXPECT_TRUE(view.gaze().fixated.empty());
  const auto place = view.attended();
  ASSERT_TRUE(place.has_value());
  EXPECT_EQ(place->eye, Eye::Right);
  EXPECT_NEAR(place->at.x, v.landmark[1].x, 1e-9);

  // The fixation event comes before its frame (tracking already off there).
  FixationEvent fix;
  view.onFixation(fix);
  v.frame = 1;
  v.tracking = false;
  view.onFrame(v);
  ASSERT_EQ(view.gaze().fixated.size(), 1u);
  EXPECT_LT((view.gaze().fixated[0] - target).norm(), 1e-6);
  v.frame = 2;
  view.onFrame(v);
  EXPECT_FALSE(view.gaze().have_estimate) << "searching: no current estimate";
  EXPECT_EQ(view.gaze().fixated.size(), 1u) << "fixated places stay";
  view.reset();
  EXPECT_TRUE(view.gaze().fixated.empty());
}

TEST(HeadView, PicturePanelsHoldTheEyeImages) {
  const StereoFrame f = eyesLookingAlongX();
  HeadView view(false);
  FrameView v;
  v.images = &f;
  view.onFrame(v);
  const HeadViewLayout& l = view.layout();
  EXPECT_TRUE(l.scene.empty());
  EXPECT_EQ(l.size.width, 640);
  cv::Mat picture;
  view.compose(HeadViewOverlays{false, false, false}, nullptr, picture);
  ASSERT_EQ(picture.size(), l.size);
  for (int e = 0; e < 2; ++e) {
    cv::Mat diff;
    cv::absdiff(picture(l.eye[e]), f.eye(static_cast<Eye>(e)).color, diff);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "eye " << e;
  }
}

// A target pursued for 2 s along a line 1 m ahead (the head base is the world here): the view
// keeps the last 1.5 s of measured and predicted points and draws them where they project.
TEST(HeadView, DrawsAPursuedTargetsMeasuredAndPredictedPaths) {
  const StereoFrame f = eyesLookingAlongX();
  HeadView view(false);
  FrameView v;
  v.images = &f;
  v.tracking = v.pursuing = true;
  for (int e = 0; e < 2; ++e) v.base_T_camera[e] = f.eye(static_cast<Eye>(e)).world_T_camera;
  const auto along = [](double t) { return Eigen::Vector3d(1.0, 0.15 - 0.15 * t, 1.2); };
  for (int k = 0; k <= 100; ++k) {
    v.frame = k;
    v.t = 0.02 * k;
    v.target_seen = k % 10 != 5;  // a frame in ten unseen: no measured point then
    v.target_measured = along(v.t) + Eigen::Vector3d(0, 0, 0.01);
    v.target_predicted = along(v.t + 0.05);
    view.onFrame(v);
  }
  const auto measured = view.measuredPath(), predicted = view.predictedPath();
  ASSERT_EQ(predicted.size(), 76u) << "1.5 s at 50 Hz, both ends";
  EXPECT_NEAR(predicted.front().t, 0.5, 1e-9);
  EXPECT_NEAR(predicted.back().t, 2.0, 1e-9);
  EXPECT_LT(measured.size(), predicted.size()) << "unseen frames leave no measured point";
  EXPECT_GE(measured.size(), 67u);
  // The newest measured point, drawn in both eye panels where it projects: green.
  cv::Mat picture;
  view.compose(HeadViewOverlays{false, true, false}, nullptr, picture);
  for (int e = 0; e < 2; ++e) {
    cv::Point2d expected[2];
    project(f, measured.back().base_point, expected);
    const auto px = view.projectBasePoint(static_cast<Eye>(e), measured.back().base_point);
    ASSERT_TRUE(px.has_value());
    EXPECT_NEAR(px->x, expected[e].x, 1e-9);
    EXPECT_NEAR(px->y, expected[e].y, 1e-9);
    const cv::Vec3b colour = picture(view.layout().eye[e])
                                 .at<cv::Vec3b>(int(std::lround(px->y)), int(std::lround(px->x)));
    EXPECT_GT(colour[1], 200) << "eye " << e;
    EXPECT_LT(colour[2], 150) << "eye " << e;
  }
  // A point behind the eyes does not project.
  EXPECT_FALSE(view.projectBasePoint(Eye::Left, Eigen::Vector3d(-1, 0, 1.2)).has_value());
  view.reset();
  EXPECT_TRUE(view.measuredPath().empty());
}

}  // namespace
}  // namespace smart
