// SimulatedCameras: the ideal camera renders as before; through a camera model a point lands
// where the true lens and mounting put it, straight edges bend and come back straight when
// undistorted, late frames show the pose they were exposed at.
#include "sim/simulated_cameras.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/egl_context.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

const Eigen::Vector3d kBall(1.0, 0.10, 1.22);

class SimulatedCamerasTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::makeTempDir("simcam-test");
    // A white wall, a small red ball, and a black card whose left edge is a long straight line
    // in the left third of the image, where the lens bends it most.
    scene_ = test::writeSceneWithHead(
        dir_, "edge.xml",
        "<geom name='wall' type='box' pos='2 0 1.2' size='0.05 3 2' rgba='0.9 0.9 0.9 1'/>\n"
        "<body name='ball_red' pos='1.0 0.10 1.22'><geom type='sphere' size='0.012' "
        "rgba='1 0 0 1'/></body>\n"
        "<body name='card_black' pos='1.9 0.15 1.2'><geom type='box' size='0.01 0.2 1.5' "
        "rgba='0.05 0.05 0.05 1'/></body>");
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static inline std::filesystem::path dir_, scene_;
};

CameraModelParams lensOnly(double k1, double k2) {
  CameraModelParams p;
  p.preset = "test";
  p.focal_error = 0.02;
  p.principal_offset_px = 4;
  p.k1 = k1;
  p.k2 = k2;
  p.zero_offset_max_deg = 0.3;
  p.vertical_misalignment_max_deg = 0.2;
  p.seed = 7;
  return p;
}

// Per row, the column of the strongest horizontal step (subpixel, parabola fit), in a band.
std::vector<cv::Point2d> edgePoints(const cv::Mat& bgr, int x0, int x1) {
  cv::Mat grey, gx;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::Sobel(grey, gx, CV_64F, 1, 0, 3);
  std::vector<cv::Point2d> points;
  for (int y = 10; y < grey.rows - 10; ++y) {
    int best = -1;
    double best_v = 0;
    for (int x = x0 + 1; x < x1 - 1; ++x)
      if (std::abs(gx.at<double>(y, x)) > best_v) best_v = std::abs(gx.at<double>(y, x)), best = x;
    if (best < 0 || best_v < 100) continue;
    const double a = std::abs(gx.at<double>(y, best - 1)), b = best_v,
                 c = std::abs(gx.at<double>(y, best + 1));
    const double denom = a - 2 * b + c;
    points.push_back({best + (denom != 0 ? 0.5 * (a - c) / denom : 0.0), double(y)});
  }
  return points;
}

// The largest distance of the points from their least-squares line x = a y + b.
double straightnessResidual(const std::vector<cv::Point2d>& p) {
  cv::Vec4d line;
  cv::fitLine(p, line, cv::DIST_L2, 0, 1e-6, 1e-6);
  double worst = 0;
  for (const cv::Point2d& q : p)
    worst = std::max(worst, std::abs((q.x - line[2]) * line[1] - (q.y - line[3]) * line[0]));
  return worst;
}

TEST_F(SimulatedCamerasTest, TheIdealCameraIsTheModelsPinholeUntouched) {
  sharedEglContext().makeCurrent();
  MujocoHead a(scene_), b(scene_);
  SimulatedCameras ideal(a, 320, 240, CameraModelParams{});
  StereoRenderer renderer(b, 320, 240);
  StereoFrame fa, fb;
  ideal.grab(fa, kRenderColor);
  renderer.render(fb, kRenderColor);
  EXPECT_TRUE(ideal.ideal());
  EXPECT_EQ(cv::norm(fa.left.color, fb.left.color, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(fa.right.color, fb.right.color, cv::NORM_INF), 0);
}

TEST_F(SimulatedCamerasTest, APointLandsWhereTheTrueLensAndMountingProjectIt) {
  sharedEglContext().makeCurrent();
  MujocoHead head(scene_);
  SimulatedCameras cameras(head, 320, 240, lensOnly(-0.25, 0.06));
  StereoFrame frame;
  cameras.grab(frame, kRenderColor | kRenderSegmentation);
  const int id = test::objectIdOf(head, "ball_red");
  for (Eye e : {Eye::Left, Eye::Right}) {
    const EyeImage& eye = frame.eye(e);
    const test::Silhouette s = test::silhouetteOf(eye.segmentation, id);
    ASSERT_GT(s.pixels, 20);
    const LensModel& lens = cameras.truth()->eye[static_cast<int>(e)].lens;
    const Eigen::Vector2d expected = lens.project(eye.world_T_camera.inverse() * kBall);
    // Pixel centres at integers in the silhouette, continuous coordinates in the lens.
    EXPECT_NEAR(s.centroid.x + 0.5, expected.x(), 0.5) << kEyeNames[static_cast<int>(e)];
    EXPECT_NEAR(s.centroid.y + 0.5, expected.y(), 0.5) << kEyeNames[static_cast<int>(e)];
    // Not where the ideal pinhole would have it: the model is doing something.
    const Eigen::Vector2d pinhole = cameras.nominal().project(head.cameraPose(e).inverse() * kBall);
    EXPECT_GT((pinhole - expected).norm(), 1.0);
  }
}

TEST_F(SimulatedCamerasTest, AStraightEdgeBendsThroughTheLensAndIsStraightUndistorted) {
  sharedEglContext().makeCurrent();
  MujocoHead head(scene_);
  SimulatedCameras cameras(head, 320, 240, lensOnly(-0.3, 0.06));
  StereoFrame frame;
  cameras.grab(frame, kRenderColor);
  const LensModel& lens = cameras.truth()->eye[0].lens;
  const auto raw = edgePoints(frame.left.color, 5, 150);
  ASSERT_GT(raw.size(), 150u);
  EXPECT_GT(straightnessResidual(raw), 0.8);
  cv::Mat undistorted;
  cv::undistort(frame.left.color, undistorted, lens.opencvK(), lens.opencvD(), lens.opencvK());
  const auto straight = edgePoints(undistorted, 5, 150);
  ASSERT_GT(straight.size(), 150u);
  EXPECT_LT(straightnessResidual(straight), 0.3);
}

TEST_F(SimulatedCamerasTest, ALateFrameShowsThePoseItWasExposedAt) {
  sharedEglContext().makeCurrent();
  MujocoHead head(scene_);
  CameraModelParams p;
  p.preset = "late";
  p.latency_frames = 1;
  SimulatedCameras cameras(head, 320, 240, p);
  StereoFrame frame;
  head.setPose(JointVector(0, 0, 0.05, 0.05));
  const Eigen::Isometry3d first = head.cameraPose(Eye::Left);
  cameras.grab(frame, kRenderColor);
  EXPECT_EQ(frame.frames_late, 0);  // a camera just switched on: its first frame
  head.setPose(JointVector(0, 0, -0.05, -0.05));
  cameras.grab(frame, kRenderColor);
  EXPECT_EQ(frame.frames_late, 1);
  EXPECT_TRUE(frame.left.world_T_camera.isApprox(first, 1e-12));
  cameras.grab(frame, kRenderColor);
  EXPECT_TRUE(frame.left.world_T_camera.isApprox(head.cameraPose(Eye::Left), 1e-12));
  head.setPose(JointVector::Zero());
  cameras.flush();
  cameras.grab(frame, kRenderColor);
  EXPECT_EQ(frame.frames_late, 0);
  EXPECT_TRUE(frame.left.world_T_camera.isApprox(head.cameraPose(Eye::Left), 1e-12));
}

// The frame says how long its images were exposed, as a real camera's metadata does: the
// controller judges from it how much a turn smears them.
TEST_F(SimulatedCamerasTest, AFrameReportsItsExposureTime) {
  sharedEglContext().makeCurrent();
  MujocoHead head(scene_);
  StereoFrame frame;
  frame.exposure_s = 1;  // a stale value from another camera
  SimulatedCameras ideal(head, 320, 240, CameraModelParams{});
  ideal.grab(frame, kRenderColor);
  EXPECT_EQ(frame.exposure_s, 0) << "an ideal camera exposes in an instant";
  CameraModelParams p;
  p.preset = "blurred";
  p.exposure_time_s = 0.012;
  SimulatedCameras blurred(head, 320, 240, p);
  blurred.grab(frame, kRenderColor);
  EXPECT_DOUBLE_EQ(frame.exposure_s, 0.012);
}

TEST_F(SimulatedCamerasTest, MountingErrorsTurnTheCamerasOnTheirShafts) {
  sharedEglContext().makeCurrent();
  MujocoHead ideal_head(scene_), head(scene_);
  SimulatedCameras cameras(head, 320, 240, lensOnly(0, 0));
  for (Eye e : {Eye::Left, Eye::Right}) {
    const EyeCameraTruth& t = cameras.truth()->eye[static_cast<int>(e)];
    const Eigen::Vector3d axis = head.cameraPose(e).linear().col(2);
    const Eigen::Vector3d nominal = ideal_head.cameraPose(e).linear().col(2);
    // Pan: the axis turned left (towards +y, the world's left at rest) by the zero offset;
    // pitch: down (towards -z) by the pitch offset.
    EXPECT_NEAR(std::atan2(axis.y(), axis.x()) - std::atan2(nominal.y(), nominal.x()),
                t.zero_offset_rad, 1e-9);
    EXPECT_NEAR(-std::asin(axis.z()) + std::asin(nominal.z()), t.pitch_offset_rad, 1e-9);
    EXPECT_GT(std::abs(t.zero_offset_rad) + std::abs(t.pitch_offset_rad), 0);
  }
}

TEST_F(SimulatedCamerasTest, SensorNoiseChangesFromFrameToFrame) {
  sharedEglContext().makeCurrent();
  MujocoHead head(scene_);
  SimulatedCameras cameras(head, 320, 240, cameraPreset("typical"));
  StereoFrame a, b;
  // One frame of latency: the second grab still shows the first exposure; the third the second.
  cameras.grab(a, kRenderColor);
  cameras.grab(a, kRenderColor);
  cameras.grab(b, kRenderColor);
  cv::Mat diff;
  cv::absdiff(a.left.color, b.left.color, diff);
  EXPECT_GT(cv::mean(diff)[0], 0.5);  // a still scene, two exposures: noise, not a copy
}

}  // namespace
}  // namespace smart
