// MujocoHead: loading and validating scenes, joint commands, sensors, determinism.
#include "sim/mujoco_head.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.h"
#include "core/image_io.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

using ::testing::HasSubstr;

std::filesystem::path tableTop() { return projectDataDir() / "scenes" / "table_top.xml"; }

std::string errorOf(const std::filesystem::path& file) {
  try {
    MujocoHead head(file);
  } catch (const SmartError& e) {
    return e.what();
  }
  return "";
}

TEST(MujocoHead, LoadsSceneWithObjectsAndClasses) {
  MujocoHead head(tableTop());
  bool found = false;
  for (const SceneObject& o : head.objects()) {
    EXPECT_NE(o.name, "head_base");
    if (o.name == "mug_red") {
      found = true;
      EXPECT_EQ(o.object_class, "mug");
      EXPECT_EQ(head.objectOfBody(o.id), &o);
    }
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(head.encoderCountsPerRevolution(), 100000);
  EXPECT_NEAR(head.baseline(), 0.12, 1e-12);
}

TEST(MujocoHead, RejectsMissingMalformedAndHeadlessScenes) {
  const std::filesystem::path dir = test::makeTempDir("head-test");
  EXPECT_THAT(errorOf(dir / "nope.xml"), HasSubstr("nope.xml: scene file not found"));
  std::ofstream(dir / "bad.xml") << "<mujoco><worldbody><geom type=\"sphere\"></worldbody>";
  EXPECT_THAT(errorOf(dir / "bad.xml"), HasSubstr("bad.xml: cannot load MJCF"));
  std::ofstream(dir / "headless.xml")
      << "<mujoco><worldbody><geom type=\"sphere\" size=\"1\"/></worldbody></mujoco>";
  EXPECT_THAT(errorOf(dir / "headless.xml"), HasSubstr("no SMART head: joint 'neck_pan' missing"));
  std::filesystem::remove_all(dir);
}

// A scene holding one ball (ball_pos, ball_size as written) whose head model is the real one with
// `from` replaced by `to`, both written to dir; returns the scene's path.
std::filesystem::path sceneWithEditedHead(const std::filesystem::path& dir, const std::string& from,
                                          const std::string& to,
                                          const std::string& ball_pos = "1 0 1.1",
                                          const std::string& ball_size = "0.05") {
  std::ifstream in(projectDataDir() / "models" / "smart_head.xml");
  std::string head((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = head.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) head.replace(at, from.size(), to);
  std::ofstream(dir / "head.xml") << head;
  std::ofstream(dir / "scene.xml")
      << "<mujoco><include file=\"head.xml\"/><worldbody>"
      << "<body name=\"ball_1\" pos=\"" << ball_pos << "\"><geom type=\"sphere\" size=\""
      << ball_size << "\"/></body></worldbody></mujoco>";
  return dir / "scene.xml";
}

TEST(MujocoHead, RefusesNumbersThatAreNotFiniteNamingTheElement) {
  const std::filesystem::path dir = test::makeTempDir("head-finite");
  auto error = [&](const std::string& from, const std::string& to,
                   const std::string& pos = "1 0 1.1", const std::string& size = "0.05") {
    return errorOf(sceneWithEditedHead(dir, from, to, pos, size));
  };
  EXPECT_EQ(error("", ""), "");  // the unedited head and ball load
  // MuJoCo 2.2 parses "nan" and "inf" anywhere; a non-finite ball would make NaN ground truth.
  EXPECT_THAT(error("", "", "1 nan 1.1"),
              HasSubstr("scene.xml: body 'ball_1': body_pos[1] is nan, every number in a scene "
                        "must be finite"));
  // The geom's size, not the body mass MuJoCo derives from it, and the unnamed geom by its body.
  EXPECT_THAT(error("", "", "1 0 1.1", "inf"), HasSubstr("of body 'ball_1': geom_size[0] is inf"));
  EXPECT_THAT(
      error("body name=\"head_base\" pos=\"0 0 1.06\"", "body name=\"head_base\" pos=\"0 0 -inf\""),
      HasSubstr("body 'head_base': body_pos[2] is -inf"));
  EXPECT_THAT(error("data=\"3.0 3.0 8.0 8.0\"", "data=\"3.0 3.0 8.0 nan\""),
              HasSubstr("numeric 'smart_velocity_limit': numeric_data[3] is nan"));
  EXPECT_THAT(error("timestep=\"0.002\"", "timestep=\"inf\""),
              HasSubstr("option: timestep[0] is inf"));
  EXPECT_THAT(error("znear=\"0.005\"", "znear=\"nan\""), HasSubstr("visual map: znear[0] is nan"));
  EXPECT_THAT(error("range=\"-0.6 0.8\"", "range=\"-0.6 inf\""),
              HasSubstr("joint 'neck_tilt': jnt_range[1] is inf"));
  std::filesystem::remove_all(dir);
}

TEST(MujocoHead, RefusesHeadValuesOutOfRangeNamingTheField) {
  const std::filesystem::path dir = test::makeTempDir("head-range");
  auto error = [&](const std::string& from, const std::string& to) {
    return errorOf(sceneWithEditedHead(dir, from, to));
  };
  // Each used to load and run: a timestep of 0 asks for infinitely many steps per frame, 1 s
  // steps skip the servo dynamics, a fraction of a count per revolution is no encoder.
  EXPECT_THAT(error("timestep=\"0.002\"", "timestep=\"0\""),
              HasSubstr("scene.xml: option timestep (s) is 0, expected a finite number in"));
  EXPECT_THAT(error("timestep=\"0.002\"", "timestep=\"1\""), HasSubstr("option timestep (s) is 1"));
  EXPECT_THAT(error("data=\"100000\"", "data=\"1000.5\""),
              HasSubstr("'smart_encoder_counts_per_rev' is 1000.5, expected a whole number"));
  EXPECT_THAT(error("data=\"100000\"", "data=\"1e300\""),
              HasSubstr("'smart_encoder_counts_per_rev' is 1e+300, expected a finite number in"));
  EXPECT_THAT(error("data=\"3.0 3.0 8.0 8.0\"", "data=\"3.0 0 8.0 8.0\""),
              HasSubstr("'smart_velocity_limit'[1] (neck_tilt, rad/s) is 0"));
  EXPECT_THAT(error("range=\"-0.6 0.8\"", "range=\"-10 10\""),
              HasSubstr("joint 'neck_tilt' range[0] (rad) is -10"));
  EXPECT_THAT(error("range=\"-0.6 0.8\"", "range=\"0.1 0.8\""),
              HasSubstr("joint 'neck_tilt' range[0] (rad) is 0.1"));  // the rest pose 0 is out
  EXPECT_THAT(error("ctrlrange=\"-0.6 0.8\"", "ctrlrange=\"-0.3 0.8\""),
              HasSubstr("actuator 'neck_tilt' ctrlrange [-0.3, 0.8] must cover its joint's range"));
  EXPECT_THAT(error("fovy=\"38.55\"", "fovy=\"0\""),
              HasSubstr("scene.xml: camera 'left_eye' fovy (deg) is 0"));
  EXPECT_THAT(error("body name=\"left_eye\" pos=\"0.03 0.06 0.06\"",
                    "body name=\"left_eye\" pos=\"0.03 -0.06 0.06\""),
              HasSubstr("baseline (left_eye pos[1] - right_eye pos[1], m) is 0, expected"));
  EXPECT_THAT(error("znear=\"0.005\"", "znear=\"0\""),
              HasSubstr("visual map znear * statistic extent (near plane, m) is 0"));
  EXPECT_THAT(error("zfar=\"30\"", "zfar=\"0.001\""),
              HasSubstr("visual map zfar * statistic extent (far plane, m) is"));
  std::filesystem::remove_all(dir);
}

TEST(MujocoHead, EyePanTurnsOnlyThatCameraAboutItsVerticalAxis) {
  MujocoHead head(tableTop());
  const Eigen::Vector3d right_before = head.cameraPose(Eye::Right).linear().col(2);
  const Eigen::Vector3d left_pos = head.cameraPose(Eye::Left).translation();
  head.setPose(JointVector(0, 0, 0.3, 0));
  const Eigen::Isometry3d left = head.cameraPose(Eye::Left);
  // Optical axis (camera +z) starts along world +x; positive pan turns it left (towards +y).
  EXPECT_TRUE(
      left.linear().col(2).isApprox(Eigen::Vector3d(std::cos(0.3), std::sin(0.3), 0), 1e-9));
  EXPECT_TRUE(left.translation().isApprox(left_pos, 1e-9))
      << "the eye turns about its optical centre";
  EXPECT_TRUE(head.cameraPose(Eye::Right).linear().col(2).isApprox(right_before, 1e-12));
}

TEST(MujocoHead, NeckTiltPitchesBothEyesDownAndNeckPanTurnsThem) {
  MujocoHead head(tableTop());
  head.setPose(JointVector(0, 0.2, 0, 0));
  for (Eye e : {Eye::Left, Eye::Right})
    EXPECT_NEAR(head.cameraPose(e).linear().col(2).z(), -std::sin(0.2), 1e-9);
  head.setPose(JointVector(-0.4, 0, 0, 0));
  for (Eye e : {Eye::Left, Eye::Right}) {
    const Eigen::Vector3d axis = head.cameraPose(e).linear().col(2);
    EXPECT_NEAR(std::atan2(axis.y(), axis.x()), -0.4, 1e-9);
  }
  // The eyes stay a baseline apart whatever the neck does.
  EXPECT_NEAR(
      (head.cameraPose(Eye::Left).translation() - head.cameraPose(Eye::Right).translation()).norm(),
      0.12, 1e-9);
}

TEST(MujocoHead, ActuatorsReachTheirTargets) {
  MujocoHead head(tableTop());
  const JointVector target(0.2, 0.1, 0.15, -0.1);
  head.setJointTargets(target);
  const int steps = static_cast<int>(0.6 / head.timestep());
  head.step(steps);
  EXPECT_NEAR(head.time(), 0.6, 1e-9);
  for (int i = 0; i < kHeadJointCount; ++i)
    EXPECT_NEAR(head.jointAngles()[i], target[i], 2e-3) << kHeadJointNames[i];
  EXPECT_LT(head.jointVelocities().norm(), 0.05);
}

// mj_step leaves body and camera poses at the state before its last integration: a render after
// it showed a moving eye 2 ms behind the angle its encoder reported (0.3 degree at 3 rad/s).
TEST(MujocoHead, CamerasAreWhereTheJointsAreAfterAStep) {
  MujocoHead head(tableTop());
  head.setJointTargets(JointVector(0, 0, 0.4, -0.4));
  int calls = 0;
  head.step(10, [&](int k) { EXPECT_EQ(k, calls++); });
  EXPECT_EQ(calls, 10);
  ASSERT_GT(std::abs(head.jointVelocities()[2]), 1.0) << "the eye must be moving";
  const Eigen::Isometry3d after_step = head.cameraPose(Eye::Left);
  head.setPose(head.jointAngles());  // recomputes the poses at the same joint angles
  const Eigen::Isometry3d at_angles = head.cameraPose(Eye::Left);
  const Eigen::Vector3d a = after_step.linear().col(2), b = at_angles.linear().col(2);
  const double angle_deg = std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
  EXPECT_LT(angle_deg, 1e-6);
  EXPECT_LT((after_step.translation() - at_angles.translation()).norm(), 1e-9);
}

TEST(MujocoHead, StepsDeterministically) {
  MujocoHead a(tableTop()), b(tableTop());
  for (MujocoHead* h : {&a, &b}) {
    h->setJointTargets(JointVector(0.3, -0.2, 0.1, 0.05));
    h->step(250);
    h->setJointTargets(JointVector(-0.1, 0.1, -0.2, 0.2));
    h->step(250);
  }
  for (int i = 0; i < kHeadJointCount; ++i) {
    EXPECT_EQ(a.jointAngles()[i], b.jointAngles()[i]);  // bit for bit
    EXPECT_EQ(a.jointVelocities()[i], b.jointVelocities()[i]);
  }
  EXPECT_NE(a.jointAngles()[0], 0.0);
}

TEST(MujocoHead, RefusesTargetsOutsideTheJointRange) {
  MujocoHead head(tableTop());
  head.setJointTargets(JointVector(0.1, 0, 0, 0));
  try {
    head.setJointTargets(JointVector(0, 0, 1.0, 0));
    FAIL() << "expected SmartError";
  } catch (const SmartError& e) {
    EXPECT_THAT(e.what(), HasSubstr("left_eye_pan"));
  }
  EXPECT_EQ(head.jointTargets()[0], 0.1) << "a refused command changes nothing";
  EXPECT_THROW(head.setJointTargets(JointVector(NAN, 0, 0, 0)), SmartError);
}

TEST(MujocoHead, TiltSensorSeesGravityAndTheTilt) {
  MujocoHead head(tableTop());
  head.step(100);
  const Eigen::Vector3d level = head.tiltAcceleration();
  EXPECT_NEAR(level.norm(), 9.81, 0.05);
  EXPECT_NEAR(level.z(), 9.81, 0.05);  // specific force points up when level
  head.setPose(JointVector(0, 0.3, 0, 0));
  head.step(100);
  const Eigen::Vector3d tilted = head.tiltAcceleration();
  EXPECT_NEAR(std::atan2(-tilted.x(), tilted.z()), 0.3, 0.02);
}

TEST(MujocoHead, BaselineIsAParameter) {
  MujocoHead head(tableTop());
  head.setBaseline(0.2);
  EXPECT_NEAR(head.baseline(), 0.2, 1e-12);
  EXPECT_NEAR(
      (head.cameraPose(Eye::Left).translation() - head.cameraPose(Eye::Right).translation()).norm(),
      0.2, 1e-9);
  EXPECT_THROW(head.setBaseline(-1), SmartError);
}

}  // namespace
}  // namespace smart

namespace smart {
namespace {

TEST(HeadKinematics, AgreesWithMujocoAtRandomPoses) {
  MujocoHead head(projectDataDir() / "scenes" / "table_top.xml");
  head.setBaseline(0.14);
  const HeadKinematics kinematics(head.geometry());
  EXPECT_NEAR(kinematics.baseline(), 0.14, 1e-12);
  uint64_t state = 12345;
  auto uniform = [&](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (int trial = 0; trial < 20; ++trial) {
    JointVector q;
    for (int i = 0; i < kHeadJointCount; ++i)
      q[i] = uniform(head.lowerLimits()[i], head.upperLimits()[i]);
    head.setPose(q);
    for (Eye e : {Eye::Left, Eye::Right}) {
      const Eigen::Isometry3d expected = head.worldTbase().inverse() * head.cameraPose(e);
      const Eigen::Isometry3d actual = kinematics.baseTcamera(e, q);
      EXPECT_TRUE(actual.matrix().isApprox(expected.matrix(), 1e-9)) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace smart
