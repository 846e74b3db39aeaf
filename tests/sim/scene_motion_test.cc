// SceneMotion: trajectories of mocap bodies: the keyframe path, its parser, and the bodies moved
// every physics step of MujocoHead.
#include "sim/scene_motion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "sim/mujoco_head.h"
#include "sim/scene_generator.h"
#include "sim/walker_scene.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

using ::testing::HasSubstr;

std::string parseError(const std::string& data) {
  try {
    parseTrajectory(data, "scene.xml: custom text 'trajectory:ball'");
  } catch (const SmartError& e) {
    return e.what();
  }
  return "";
}

TEST(KeyframePath, PassesThroughEveryKeyAndRestsBeyondTheEnds) {
  const KeyframePath path = parseTrajectory("0 1 0 1; 1 1 0.5 1; 3 2 0.5 1.5", "t");
  EXPECT_FALSE(path.loops());
  for (const auto& key : path.keys())
    EXPECT_LT((path.position(key.t) - key.position).norm(), 1e-12);
  EXPECT_LT((path.position(-1) - Eigen::Vector3d(1, 0, 1)).norm(), 1e-12);
  EXPECT_LT((path.position(10) - Eigen::Vector3d(2, 0.5, 1.5)).norm(), 1e-12);
  // At rest at both ends: no jump of velocity where the rest begins.
  EXPECT_LT(path.velocity(1e-9).norm(), 1e-6);
  EXPECT_LT(path.velocity(3 - 1e-9).norm(), 1e-6);
  EXPECT_EQ(path.velocity(5).norm(), 0);
}

TEST(KeyframePath, VelocityIsTheDerivativeOfPositionAndContinuousAtKeys) {
  const KeyframePath path = parseTrajectory("0 0 0 0; 0.5 1 2 0; 1.5 0 1 1; 2 3 0 0", "t");
  for (double t = 0.05; t < 2; t += 0.0731) {
    const Eigen::Vector3d numeric = (path.position(t + 1e-6) - path.position(t - 1e-6)) / 2e-6;
    EXPECT_LT((numeric - path.velocity(t)).norm(), 1e-5) << t;
  }
  // Catmull-Rom tangents at an inner key: the chord from the key before to the key after.
  EXPECT_LT((path.velocity(0.5 - 1e-9) - path.velocity(0.5 + 1e-9)).norm(), 1e-6);
  EXPECT_LT((path.velocity(0.5) - Eigen::Vector3d(0, 1, 1) / 1.5).norm(), 1e-9);
}

TEST(KeyframePath, ALoopRepeatsWithItsPeriodAndIsSmoothAcrossTheSeam) {
  // A square at 1 s per side, back where it began at t = 4.
  const KeyframePath path =
      parseTrajectory("loop 0 0 0 0; 1 1 0 0; 2 1 1 0; 3 0 1 0; 4 0 0 0", "t");
  EXPECT_TRUE(path.loops());
  for (double t : {0.3, 1.7, 2.2, 3.9})
    EXPECT_LT((path.position(t) - path.position(t + 8)).norm(), 1e-9) << t;
  EXPECT_LT((path.velocity(4 - 1e-9) - path.velocity(4 + 1e-9)).norm(), 1e-6);
  EXPECT_GT(path.velocity(4).norm(), 0.1);  // it moves on through the seam
}

TEST(KeyframePath, SampledSinusoidFollowsTheSineClosely) {
  // 40 keys per period of a 0.5 Hz, 0.2 m sine: within 0.1 mm of it everywhere.
  std::string data = "loop";
  for (int k = 0; k <= 40; ++k) {
    const double t = k * 0.05;
    data += (k ? "; " : " ") + std::to_string(t) + " 1 " +
            std::to_string(0.2 * std::sin(M_PI * t)) + " 1";
  }
  const KeyframePath path = parseTrajectory(data, "t");
  for (double t = 0; t < 4; t += 0.0137)
    EXPECT_NEAR(path.position(t).y(), 0.2 * std::sin(M_PI * t), 1e-4) << t;
}

TEST(KeyframePath, AKeyAtTheSamePlaceAsItsNeighbourIsARestWithoutOvershoot) {
  // Standing from 0 to 1 s, then off along x: a chord tangent at t = 1 would move the body
  // backwards before it starts.
  const KeyframePath path = parseTrajectory("0 0 0 0; 1 0 0 0; 2 1 0 0; 3 3 0 0", "t");
  for (double t = 0; t <= 1.5; t += 0.01) EXPECT_GE(path.position(t).x(), 0) << t;
  EXPECT_EQ(path.velocity(1.0).norm(), 0);
  EXPECT_EQ(path.position(0.5), Eigen::Vector3d::Zero());
  EXPECT_GT(path.velocity(2.0).x(), 0);
}

TEST(KeyframePath, MalformedDataIsRefusedNamingTheItem) {
  EXPECT_THAT(parseError(""), HasSubstr("trajectory:ball': 0 keyframes, expected at least 2"));
  EXPECT_THAT(parseError("0 1 2 3"), HasSubstr("1 keyframes, expected at least 2"));
  EXPECT_THAT(parseError("0 1 2 3; 1 1 2"),
              HasSubstr("keyframe 2 is \"1 1 2\", expected four finite numbers \"t x y z\""));
  EXPECT_THAT(parseError("0 1 2 3;; 1 1 2 3"), HasSubstr("keyframe 2 is \"\""));
  EXPECT_THAT(parseError("0 1 2 3; 1 1 x 3"), HasSubstr("keyframe 2 is \"1 1 x 3\""));
  EXPECT_THAT(parseError("0 1 2 3; 1 1 nan 3"), HasSubstr("keyframe 2"));
  EXPECT_THAT(parseError("0 1 2 3; 1 1 2 3; 1 0 0 0"),
              HasSubstr("keyframe 3 has t = 1 s, expected later than keyframe 2's 1 s"));
  EXPECT_THAT(parseError("-1 1 2 3; 1 1 2 3"),
              HasSubstr("keyframe 1 has t = -1 s, expected t >= 0"));
  EXPECT_THAT(parseError("loop 0 0 0 0; 1 1 0 0; 2 1 1 0"),
              HasSubstr("a loop's last keyframe (1 1 0) must be at its first keyframe's position"));
  EXPECT_THAT(parseError("loops 0 0 0 0; 1 1 0 0"), HasSubstr("keyframe 1 is \"loops 0 0 0 0\""));
  // A trailing ';' is allowed.
  EXPECT_EQ(parseError("0 1 2 3; 1 1 2 3;"), "");
}

std::string loadError(const std::string& body, const std::string& custom) {
  const std::filesystem::path dir = test::makeTempDir("motion-test");
  const auto file = test::writeSceneWithHead(dir, "moving.xml", body, "", custom);
  std::string error;
  try {
    MujocoHead head(file);
  } catch (const SmartError& e) {
    error = e.what();
  }
  std::filesystem::remove_all(dir);
  return error;
}

constexpr const char* kBall =
    "<body name=\"ball\" mocap=\"true\" pos=\"1 0 1.2\"><geom type=\"sphere\" "
    "size=\"0.05\"/></body>";

TEST(SceneMotion, BadTrajectoriesAreRefusedNamingTheFileTextAndBody) {
  EXPECT_THAT(loadError(kBall, "<text name=\"trajectory:\" data=\"0 1 0 1; 1 1 1 1\"/>"),
              HasSubstr("moving.xml: custom text 'trajectory:': names no body"));
  EXPECT_THAT(loadError(kBall, "<text name=\"trajectory:bal\" data=\"0 1 0 1; 1 1 1 1\"/>"),
              HasSubstr("custom text 'trajectory:bal': no body named 'bal'"));
  EXPECT_THAT(
      loadError("<body name=\"box\" pos=\"1 0 1\"><geom type=\"box\" size=\"0.1 0.1 0.1\"/></body>",
                "<text name=\"trajectory:box\" data=\"0 1 0 1; 1 1 1 1\"/>"),
      HasSubstr("body 'box' must be a top-level mocap body"));
  EXPECT_THAT(loadError(kBall, "<text name=\"trajectory:ball\" data=\"0 1 0 1; 1 1 1\"/>"),
              HasSubstr("moving.xml: custom text 'trajectory:ball': keyframe 2 is \"1 1 1\""));
  EXPECT_EQ(loadError(kBall, "<text name=\"trajectory:ball\" data=\"0 1 0 1; 1 1 1 1\"/>"), "");
}

TEST(SceneMotion, MujocoHeadMovesTheBodyEveryStepAndResetsIt) {
  const std::filesystem::path dir = test::makeTempDir("motion-test");
  const auto file = test::writeSceneWithHead(
      dir, "moving.xml", kBall, "",
      "<text name=\"trajectory:ball\" data=\"0 1 0 1.2; 1 1 0.5 1.2; 2 1 0 1.2\"/>");
  MujocoHead head(file);
  ASSERT_EQ(head.motion().movers().size(), 1u);
  const SceneMotion::Mover& mover = head.motion().movers()[0];
  EXPECT_EQ(mover.name, "ball");
  int ball = -1;
  for (const SceneObject& o : head.objects())
    if (o.name == "ball") ball = o.id;
  ASSERT_GE(ball, 0);
  EXPECT_LT((head.bodyPosition(ball) - Eigen::Vector3d(1, 0, 1.2)).norm(), 1e-12);
  // After any number of steps the body is where its path is at the head's time (the poses are
  // recomputed after the last step: a render shows it there).
  for (int k = 0; k < 5; ++k) {
    head.step(37);
    EXPECT_LT((head.bodyPosition(ball) - mover.path.position(head.time())).norm(), 1e-12);
  }
  EXPECT_GT(head.bodyPosition(ball).y(), 0.05);
  head.reset();
  EXPECT_LT((head.bodyPosition(ball) - Eigen::Vector3d(1, 0, 1.2)).norm(), 1e-12);
  std::filesystem::remove_all(dir);
}

TEST(SceneMotion, TheHandMadeMovingScenesLoad) {
  for (const char* name : {"pendulum_ball.xml", "walking_person.xml"}) {
    MujocoHead head(projectDataDir() / "scenes" / name);
    EXPECT_FALSE(head.motion().empty()) << name;
  }
}

// A generated walker (smart scene --walker): the same seed writes the same text; the scene loads
// with a walker on its first mover, "person"; the walk keeps to issue 27's ranges (crossing at
// 1.5-4 m, 0.5-1.5 m/s; the path at most 10 % faster than the faster stretch), stands
// still at the stop for its time, and ends where it was drawn to; the tall table object lies on
// the line of sight to the way back's middle.
TEST(WalkerScene, AGeneratedWalkerCrossesStopsAndWalksBackWithinItsRanges) {
  const std::filesystem::path dir = test::makeTempDir("walker-scene-test");
  for (uint64_t seed : {3u, 4u, 5u, 6u, 7u, 8u}) {
    const WalkerSceneSpec w = drawWalkerScene(seed);
    EXPECT_GE(w.cross_distance_m, 1.5);
    EXPECT_LE(w.cross_distance_m, 4.0);
    EXPECT_GE(std::min(w.cross_speed_m_s, w.back_speed_m_s), 0.5);
    EXPECT_LE(std::max(w.cross_speed_m_s, w.back_speed_m_s), 1.5);
    const std::string text = walkerSceneXml(w, headIncludePathFor(dir / "w.xml", headModelFile()));
    EXPECT_EQ(text, walkerSceneXml(drawWalkerScene(seed),
                                   headIncludePathFor(dir / "w.xml", headModelFile())));
    const std::filesystem::path file = dir / ("walker_" + std::to_string(seed) + ".xml");
    writeTextAtomically(file, text);
    MujocoHead head(file);
    ASSERT_EQ(head.motion().walkers().size(), 1u);
    EXPECT_EQ(head.motion().walkers()[0].mover, 0);
    const SceneMotion::Mover& person = head.motion().movers()[0];
    EXPECT_EQ(person.name, "person");
    const KeyframePath& path = person.path;
    const double fastest = std::max(w.cross_speed_m_s, w.back_speed_m_s);
    double stood = 0;
    for (double t = 0; t < w.walk_end_s; t += 0.01) {
      const double speed = path.velocity(t).norm();
      EXPECT_LE(speed, fastest * 1.1) << "seed " << seed << " t " << t;
      stood += speed < 1e-9 ? 0.01 : 0;
      EXPECT_GT(path.position(t).x(), 1.4) << "seed " << seed << " t " << t;
    }
    EXPECT_NEAR(stood, w.stand_s, 0.03) << "seed " << seed;
    EXPECT_LT((path.position(w.walk_end_s + 1).head<2>() - w.end).norm(), 1e-3);
    const double start_azimuth =
        std::atan2(path.position(0).y(), path.position(0).x()) * 180 / M_PI;
    EXPECT_NEAR(start_azimuth, w.start_side * w.start_azimuth_deg, 0.01);
    int vase = -1;
    for (const SceneObject& o : head.objects())
      if (o.name == "vase_tall") vase = o.id;
    ASSERT_GE(vase, 0);
    const Eigen::Vector3d v = head.bodyPosition(vase);
    EXPECT_NEAR(std::atan2(v.y(), v.x()) * 180 / M_PI, w.occluder_azimuth_deg, 0.01);
  }
  std::filesystem::remove_all(dir);
}

TEST(Gait, PairsInAnyOrderAndBadWordsNamed) {
  const GaitSpec g = parseGait("knee 30 stride 1.2", "gait:p");
  EXPECT_EQ(g.stride_m, 1.2);
  EXPECT_EQ(g.knee_deg, 30);
  EXPECT_EQ(g.hip_deg, GaitSpec{}.hip_deg);
  auto error = [](const char* data) {
    try {
      parseGait(data, "gait:p");
    } catch (const SmartError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error("speed 2"), HasSubstr("gait:p: unknown key 'speed'"));
  EXPECT_THAT(error("stride"), HasSubstr("'stride' needs a finite number"));
  EXPECT_THAT(error("stride 0"), HasSubstr("'stride' is 0, expected > 0 m"));
  EXPECT_THAT(error("hip -5"), HasSubstr("'hip' is -5, expected >= 0 degrees"));
}

// A figure with the six gait joints, walking along +y at 1 m/s from t = 1 to 3 s, then standing.
constexpr const char* kWalker =
    "<body name=\"p\" mocap=\"true\" pos=\"2 0 1\"><geom type=\"capsule\" fromto=\"0 0 -0.2 0 0 "
    "0.2\" size=\"0.15\"/>"
    "<body name=\"tl\" pos=\"0 0.1 -0.3\"><joint name=\"p_hip_l\" axis=\"0 -1 0\"/><geom "
    "type=\"capsule\" fromto=\"0 0 0 0 0 -0.4\" size=\"0.05\" contype=\"0\" conaffinity=\"0\"/>"
    "<body name=\"sl\" pos=\"0 0 -0.4\"><joint name=\"p_knee_l\" axis=\"0 1 0\"/><geom "
    "type=\"sphere\" size=\"0.05\" contype=\"0\" conaffinity=\"0\"/></body></body>"
    "<body name=\"tr\" pos=\"0 -0.1 -0.3\"><joint name=\"p_hip_r\" axis=\"0 -1 0\"/><geom "
    "type=\"capsule\" fromto=\"0 0 0 0 0 -0.4\" size=\"0.05\" contype=\"0\" conaffinity=\"0\"/>"
    "<body name=\"sr\" pos=\"0 0 -0.4\"><joint name=\"p_knee_r\" axis=\"0 1 0\"/><geom "
    "type=\"sphere\" size=\"0.05\" contype=\"0\" conaffinity=\"0\"/></body></body>"
    "<body name=\"al\" pos=\"0 0.2 0.1\"><joint name=\"p_shoulder_l\" axis=\"0 -1 0\"/><geom "
    "type=\"sphere\" size=\"0.04\" contype=\"0\" conaffinity=\"0\"/></body>"
    "<body name=\"ar\" pos=\"0 -0.2 0.1\"><joint name=\"p_shoulder_r\" axis=\"0 -1 0\"/><geom "
    "type=\"sphere\" size=\"0.04\" contype=\"0\" conaffinity=\"0\"/></body></body>";
constexpr const char* kWalk =
    "<text name=\"trajectory:p\" data=\"0 2 0 1; 1 2 0 1; 1.5 2 0.5 1; 2 2 1 1; 2.5 2 1.5 1; "
    "3 2 2 1; 5 2 2 1\"/><text name=\"gait:p\" data=\"stride 1.0 hip 20 knee 30 arm 10\"/>";

TEST(Gait, AWalkerFacesItsWayAndSwingsItsLimbsWithItsPace) {
  const std::filesystem::path dir = test::makeTempDir("gait-test");
  const auto file = test::writeSceneWithHead(dir, "walker.xml", kWalker, "", kWalk);
  MujocoHead head(file);
  ASSERT_EQ(head.motion().walkers().size(), 1u);
  const SceneMotion& motion = head.motion();
  const SceneMotion::Walker& w = motion.walkers()[0];
  // It walks along +y: it faces +y (90 degrees), before it starts and after it stops too.
  for (double t : {0.5, 2.0, 4.5}) EXPECT_NEAR(motion.headingAt(w, t), M_PI / 2, 0.05) << t;
  // The distance walked is the path's length; standing, it does not grow.
  EXPECT_NEAR(motion.distanceAt(w, 4.0), 2.0, 0.02);
  EXPECT_NEAR(motion.distanceAt(w, 4.5), motion.distanceAt(w, 4.0), 1e-9);
  const mjModel_* m = head.model();
  mjData_* d = head.data();
  auto angle = [&](int j) { return d->qpos[w.qpos[j]]; };
  double max_hip = 0;
  for (double t = 1.6; t < 2.6; t += 0.01) {
    motion.apply(d, t);
    max_hip = std::max(max_hip, std::abs(angle(0)));
    EXPECT_NEAR(angle(1), -angle(0), 1e-12);            // the legs swing against each other
    EXPECT_NEAR(angle(4), -angle(0) * 10 / 20, 1e-12);  // the left arm against the left leg
    EXPECT_GE(std::min(angle(2), angle(3)), 0);         // knees bend one way only
  }
  EXPECT_NEAR(max_hip, 20 * M_PI / 180, 0.01);  // at full pace (1 m/s), the full swing
  // One gait cycle per stride: at 1 m/s and a 1 m stride, the swing repeats after 1 s.
  motion.apply(d, 1.8);
  const double hip = angle(0);
  motion.apply(d, 2.3);
  EXPECT_NEAR(angle(0), -hip, 0.02);  // half a cycle later
  // Standing, the limbs hang straight.
  motion.apply(d, 4.5);
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(angle(j), 0, 1e-9) << j;
  (void)m;
  std::filesystem::remove_all(dir);
}

TEST(Gait, AGaitWithoutATrajectoryOrAJointIsRefusedNamingIt) {
  EXPECT_THAT(loadError(kWalker, "<text name=\"gait:p\" data=\"stride 1\"/>"),
              HasSubstr("custom text 'gait:p': 'p' has no trajectory"));
  std::string without_knee = kWalker;
  without_knee.replace(without_knee.find("p_knee_r"), 8, "p_kneeXr");
  EXPECT_THAT(loadError(without_knee, kWalk),
              HasSubstr("the walker needs a hinge joint named 'p_knee_r'"));
}

}  // namespace
}  // namespace smart
