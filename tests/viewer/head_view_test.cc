// HeadView without a window or GL: the panels' layout, the landmark triangulated in the world
// for the scene view, fixations kept until a reset, and the attended place.
#include "viewer/head_view.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace smart
