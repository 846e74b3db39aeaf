// CalibratedHead: with a calibration of the simulated cameras, the undistorted images are the
// ideal pinhole of the level camera at the corrected angles; zero offsets go into the angles read
// and out of the targets written; a calibration for another image size is refused.
#include "backends/calibrated_head.h"

#include <gtest/gtest.h>

#include "backends/backend_factory.h"
#include "calibration/calibration_file.h"
#include "core/error.h"
#include "sim/sim_head.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

const Eigen::Vector3d kBall(1.0, 0.05, 1.25);

// The typical camera's geometry only (no noise, no latency): the images are deterministic.
CameraModelParams typicalGeometry() {
  CameraModelParams p = cameraPreset("typical");
  p.read_noise_sigma = p.shot_noise_gain = p.vignetting = 0;
  p.exposure_difference = p.white_balance_difference = p.exposure_time_s = 0;
  p.latency_frames = 0;
  p.zero_offset_max_deg = 0.6;  // offsets large enough to matter at the pixel level
  p.vertical_misalignment_max_deg = 0.6;
  return p;
}

// The centroid (continuous coordinates) of the image's red, weighted by its excess over green.
cv::Point2d redCentroid(const cv::Mat& bgr) {
  double sx = 0, sy = 0, sw = 0;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b c = bgr.at<cv::Vec3b>(y, x);
      const double w = std::max(0, int(c[2]) - int(c[1]) - 60);
      sx += w * (x + 0.5), sy += w * (y + 0.5), sw += w;
    }
  return {sx / sw, sy / sw};
}

class CalibratedHeadTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::makeTempDir("calibrated-head-test");
    scene_ = test::writeSceneWithHead(
        dir_, "ball.xml",
        "<geom name='wall' type='box' pos='3 0 1.2' size='0.05 3 2' rgba='0.6 0.6 0.6 1'/>\n"
        "<body name='ball_red' pos='1.0 0.05 1.25'><geom type='sphere' size='0.025' "
        "rgba='1 0 0 1'/></body>");
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static inline std::filesystem::path dir_, scene_;
};

TEST_F(CalibratedHeadTest, UndistortedImagesAreThePinholeOfTheLevelCamera) {
  SimHeadOptions so;
  so.scene = scene_;
  so.camera = typicalGeometry();
  auto sim = std::make_unique<SimHead>(so);
  const CameraPairTruth truth = *sim->cameras().truth();
  const HeadKinematics kinematics(sim->mujoco().geometry());
  const Eigen::Isometry3d world_T_base = sim->mujoco().worldTbase();
  CalibratedHead head(std::move(sim), calibrationOfTruth(truth, 0.12), 320, 240);

  const JointVector q(0.0, 0.0, 0.03, -0.02);
  head.placeAt(q);
  const HeadState s = head.read();
  EXPECT_NEAR(s.angles[2], q[2], 1e-4);  // the true pan: encoder + zero offset
  EXPECT_NEAR(s.angles[3], q[3], 1e-4);
  StereoFrame frame;
  head.grab(frame);
  for (Eye e : {Eye::Left, Eye::Right}) {
    const Eigen::Vector3d p =
        kinematics.baseTcamera(e, s.angles).inverse() * (world_T_base.inverse() * kBall);
    const Eigen::Vector2d expected = head.camera().project(p);
    // The ball's red, weighted by how red: the colour image is resampled bilinearly (labels by
    // nearest neighbour twice would move a small silhouette's centroid by half a pixel).
    const cv::Point2d seen = redCentroid(frame.eye(e).color);
    EXPECT_NEAR(seen.x, expected.x(), 0.5) << kEyeNames[static_cast<int>(e)];
    EXPECT_NEAR(seen.y, expected.y(), 0.5) << kEyeNames[static_cast<int>(e)];
    EXPECT_EQ(frame.eye(e).camera.cx, 160);
  }
}

TEST_F(CalibratedHeadTest, ZeroOffsetsGoIntoTheAnglesAndOutOfTheTargets) {
  SimHeadOptions so;
  so.scene = scene_;
  so.camera = typicalGeometry();
  auto sim = std::make_unique<SimHead>(so);
  SimHead& inner = *sim;
  const CameraPairTruth truth = *sim->cameras().truth();
  const JointLimits inner_limits = inner.limits();
  CalibratedHead head(std::move(sim), calibrationOfTruth(truth, 0.12), 320, 240);
  for (int e = 0; e < 2; ++e) {
    const int j = 2 + e;
    EXPECT_NEAR(head.limits().upper[j], inner_limits.upper[j] + truth.eye[e].zero_offset_rad,
                1e-12);
  }
  head.write(JointVector(0, 0, 0.1, -0.1));
  head.wait(1.0);
  const HeadState raw = inner.read(), corrected = head.read();
  EXPECT_NEAR(raw.angles[2], 0.1 - truth.eye[0].zero_offset_rad, 2e-3);
  EXPECT_NEAR(corrected.angles[2], 0.1, 2e-3);
  EXPECT_NEAR(corrected.angles[3], -0.1, 2e-3);
}

TEST_F(CalibratedHeadTest, ACalibrationForAnotherSizeIsRefusedNamingTheFile) {
  const std::filesystem::path file = dir_ / "other_size.yml";
  const StereoCalibration c = calibrationOfTruth(
      drawCameraPair(typicalGeometry(),
                     PinholeCamera::fromVerticalFov(38.55 * M_PI / 180, 320, 240)),
      0.12);
  writeCalibration(file, c);
  BackendOptions o;
  o.scene = scene_.string();
  o.width = 640;
  o.height = 480;
  o.calibration = file.string();
  try {
    makeBackend(o);
    FAIL() << "a 320x240 calibration accepted for 640x480 images";
  } catch (const SmartError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file.string()), std::string::npos) << m;
    EXPECT_NE(m.find("320x240"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace smart
