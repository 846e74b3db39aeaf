// The motion conspicuity map on rendered frames of the simulated head: the head's own turn (eyes,
// neck and tilt) leaves no motion once undone, a ball moving among still objects is where the map
// peaks even while the eyes turn, and a search with the map on attends to the ball first.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "controllers/landmark_search.h"
#include "core/error.h"
#include "core/image_io.h"
#include "saliency/motion_conspicuity.h"
#include "sim/sim_head.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

double mapMaximum(const cv::Mat& m, cv::Point* at = nullptr) {
  double max_value = 0;
  cv::minMaxLoc(m, nullptr, &max_value, nullptr, at);
  return max_value;
}

// The left eye's frame rendered at pose q, kept by motion at time t with the orientation of
// pose `told` (q itself, or an older pose as if the head's turn were not known).
void addLeftFrame(SimHead& head, MotionConspicuity& motion, const JointVector& q, double t,
                  const JointVector& told) {
  head.placeAt(q);
  StereoFrame frame;
  head.grab(frame);
  const HeadKinematics kinematics(head.mujoco().geometry());
  motion.addFrame(frame.left.color, kinematics.baseTcamera(Eye::Left, told), frame.left.camera, t);
}

TEST(MotionMap, TheHeadsOwnTurnIsUndone) {
  SimHead head(SimHeadOptions{.scene = projectDataDir() / "scenes" / "table_top.xml"});
  const JointVector q0(0.04, 0.03, 0.02, -0.02);
  // Neck pan 1.7, tilt 1.1, left eye 2.9 degrees: every joint of the left camera's chain.
  const JointVector q1 = q0 + JointVector(0.03, 0.02, 0.05, 0.04);
  const JointVector q2 = q1 + JointVector(-0.01, 0.01, 0.02, 0.01);
  MotionConspicuity undone, not_undone;
  addLeftFrame(head, undone, q0, 0.0, q0);
  addLeftFrame(head, undone, q1, 0.1, q1);
  addLeftFrame(head, undone, q2, 0.2, q2);
  addLeftFrame(head, not_undone, q0, 0.0, q0);
  addLeftFrame(head, not_undone, q1, 0.1, q0);
  addLeftFrame(head, not_undone, q2, 0.2, q0);
  cv::Mat m_undone, m_not;
  const double residue = undone.compute(m_undone);
  const double change = not_undone.compute(m_not);
  ASSERT_TRUE(undone.compared()) << "the neck's 1-2 mm are within max_translation_m";
  // Undone, what is left is the neck's parallax and resampling: no more than a faint edge.
  EXPECT_LT(mapMaximum(m_undone), 0.1) << "strongest change after the floor " << residue;
  // Not undone, the 3-degree turn is motion everywhere there are edges: the mechanism is needed.
  EXPECT_GT(change, 0.1);
  EXPECT_GT(mapMaximum(m_not), 0.5);
}

// A dark grey ball swinging across at 0.6 m/s, 1.6 m ahead, in front of a red box, a blue cylinder
// and a yellow card that stand still, the ball below them.
std::filesystem::path writeMovingBallScene(const std::string& dir) {
  return test::writeSceneWithHead(
      dir, "moving_ball.xml",
      "<light pos=\"0.5 0 3\" dir=\"0 0 -1\" diffuse=\"0.8 0.8 0.8\"/>"
      "<geom type=\"plane\" pos=\"0 0 0\" size=\"5 5 0.1\" rgba=\"0.35 0.33 0.3 1\"/>"
      "<geom type=\"box\" pos=\"2.2 0.45 1.2\" size=\"0.08 0.12 0.12\" rgba=\"0.9 0.1 0.1 1\"/>"
      "<geom type=\"cylinder\" pos=\"2.4 -0.5 1.1\" size=\"0.08 0.15\" rgba=\"0.1 0.2 0.9 1\"/>"
      "<geom type=\"box\" pos=\"2.6 0.05 1.45\" size=\"0.01 0.15 0.1\" rgba=\"0.9 0.85 0.1 1\"/>"
      "<body name=\"ball\" mocap=\"true\" pos=\"1.6 -0.2 0.9\"><geom type=\"sphere\" "
      "size=\"0.05\" rgba=\"0.32 0.32 0.32 1\"/></body>",
      "",
      "<text name=\"trajectory:ball\" data=\"loop 0 1.6 -0.2 0.9; 0.5 1.6 -0.45 0.9; 1.5 "
      "1.6 0.05 0.9; 2 1.6 -0.2 0.9\"/>");
}

// The ball's centre and radius in an eye's image, from the world and the camera's pose.
struct BallInImage {
  Eigen::Vector2d centre;
  double radius_px = 0;
};
BallInImage ballIn(SimHead& head, Eye eye, const PinholeCamera& camera) {
  int ball = -1;
  for (const SceneObject& o : head.mujoco().objects())
    if (o.name == "ball") ball = o.id;
  EXPECT_GE(ball, 0);
  const Eigen::Vector3d p =
      head.mujoco().cameraPose(eye).inverse() * head.mujoco().bodyPosition(ball);
  return {camera.project(p), 0.05 / p.z() * camera.fx};
}

TEST(MotionMap, PeaksOnTheBallThatMovesWhileTheEyesTurn) {
  const std::string dir = test::makeTempDir("motion-map-test");
  SimHead head(SimHeadOptions{.scene = writeMovingBallScene(dir)});
  const HeadKinematics kinematics(head.mujoco().geometry());
  MotionConspicuity motion;
  StereoFrame frame;
  // Eleven frames 20 ms apart, the eyes slewing towards 3 degrees left of where they began.
  head.write(JointVector(0, 0, 0.05, 0.05));
  for (int k = 0; k < 11; ++k) {
    const HeadState s = head.read();
    head.grab(frame);
    motion.addFrame(frame.left.color, kinematics.baseTcamera(Eye::Left, s.angles),
                    frame.left.camera, s.time);
    if (k < 10) head.wait(0.02);
  }
  const HeadState s = head.read();
  EXPECT_GT(std::abs(s.angles[2]), 0.01) << "the eye turned";
  cv::Mat m;
  ASSERT_GT(motion.compute(m), 0);
  cv::Point peak;
  EXPECT_GT(mapMaximum(m, &peak), 0.5);
  const BallInImage ball = ballIn(head, Eye::Left, frame.left.camera);
  const double scale = double(frame.left.camera.width) / m.cols;
  const Eigen::Vector2d peak_px((peak.x + 0.5) * scale - 0.5, (peak.y + 0.5) * scale - 0.5);
  EXPECT_LT((peak_px - ball.centre).norm(), 2 * ball.radius_px + 2 * scale)
      << "peak at " << peak_px.transpose() << ", ball at " << ball.centre.transpose();
  std::filesystem::remove_all(dir);
}

// Whether the first region of each eye's scan path is on the ball, after 0.2 s of frames with
// the head still, with the motion map or without.
std::array<bool, 2> firstRegionsOnTheBall(bool motion_map) {
  const std::string dir = test::makeTempDir("motion-map-test");
  SimHead head(SimHeadOptions{.scene = writeMovingBallScene(dir)});
  const HeadKinematics kinematics(head.mujoco().geometry());
  SaliencyParams saliency;
  saliency.motion.enabled = motion_map;
  LandmarkSearch search(saliency, SearchParams{}, LandmarkParams{}, nullptr);
  const HeadIor ior(kinematics, IorParams{});
  StereoFrame frame;
  std::array<cv::Mat, 2> color;
  HeadState s;
  for (int k = 0; k < 11; ++k) {
    if (k > 0) head.wait(0.02);
    s = head.read();
    head.grab(frame);
    color = {frame.left.color, frame.right.color};
    search.observe(color, kinematics, s.angles, frame.left.camera, s.time, true);
  }
  search.attend(color, ior, s.angles, frame.left.camera);
  if (motion_map) {
    EXPECT_GT(mapMaximum(search.maps()[0].motion), 0.5) << "the map was added";
  } else {
    EXPECT_TRUE(search.maps()[0].motion.empty());
  }
  std::array<bool, 2> on{};
  for (int e = 0; e < 2; ++e) {
    const auto& regions = search.regions()[e].regions;
    EXPECT_FALSE(regions.empty());
    if (regions.empty()) continue;
    const BallInImage b = ballIn(head, static_cast<Eye>(e), frame.left.camera);
    on[e] = (Eigen::Vector2d(regions[0].x, regions[0].y) - b.centre).norm() < 2 * b.radius_px;
  }
  std::filesystem::remove_all(dir);
  return on;
}

TEST(MotionMap, WithItTheMovingBallIsTheFirstRegionOfBothEyes) {
  EXPECT_EQ(firstRegionsOnTheBall(true), (std::array<bool, 2>{true, true}));
  // The still objects outshine the grey ball in the static map: what draws attention is motion.
  EXPECT_EQ(firstRegionsOnTheBall(false), (std::array<bool, 2>{false, false}));
}

TEST(MotionMap, BadParametersAndImagesAreRefusedNamingThem) {
  MotionParams p;
  p.max_age_s = 0.15;
  EXPECT_THROW(
      {
        try {
          MotionConspicuity m(p);
        } catch (const SmartError& e) {
          EXPECT_NE(std::string(e.what()).find("max_age_s >= 2 baseline_s"), std::string::npos)
              << e.what();
          throw;
        }
      },
      SmartError);
  MotionConspicuity m;
  PinholeCamera camera = PinholeCamera::fromVerticalFov(0.7, 320, 240);
  EXPECT_THROW(m.addFrame(cv::Mat(120, 160, CV_8UC3, cv::Scalar::all(0)),
                          Eigen::Isometry3d::Identity(), camera, 0),
               SmartError);
  EXPECT_THROW(m.addFrame(cv::Mat(240, 320, CV_32FC1, cv::Scalar::all(0)),
                          Eigen::Isometry3d::Identity(), camera, 0),
               SmartError);
  // Without a second and third frame there is no motion map: zeros, not an error.
  m.addFrame(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(90)), Eigen::Isometry3d::Identity(), camera,
             0);
  cv::Mat out;
  EXPECT_EQ(m.compute(out), 0);
  EXPECT_EQ(mapMaximum(out), 0);
  EXPECT_FALSE(m.compared());
}

}  // namespace
}  // namespace smart
