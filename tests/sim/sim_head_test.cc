// SimHead as a HeadBackend: placeAt() puts the head at rest at a pose at once (what a run's start
// pose and the viewer's reset use), and it stays there while time passes.
#include "sim/sim_head.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "sim/sim_stereo_source.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

TEST(SimHead, PlaceAtPutsTheHeadAtRestThereAtOnce) {
  const std::filesystem::path dir = test::makeTempDir("sim-head-test");
  const std::filesystem::path scene = test::writeSceneWithHead(
      dir, "wall.xml", "<geom name='wall' type='box' pos='3 0 1.2' size='0.05 3 2'/>");
  SimHead head(SimHeadOptions{.scene = scene});
  const JointVector q(0.1, -0.05, 0.04, -0.03);
  head.placeAt(q);
  // One encoder count is 2 pi / 100000 rad.
  const double count = 2 * M_PI / head.encoder().counts_per_revolution;
  HeadState s = head.read();
  EXPECT_LE((s.angles - q).cwiseAbs().maxCoeff(), count);
  EXPECT_EQ(s.velocities.cwiseAbs().maxCoeff(), 0.0);
  head.wait(0.2);
  s = head.read();
  EXPECT_LT((s.angles - q).cwiseAbs().maxCoeff(), 1e-3) << "the targets are at q too";
  std::filesystem::remove_all(dir);
}

// The serial head's cameras (`--cameras sim`) render the scene at the clock the firmware
// reports: a moving body is where its path is that long after the first grab, whatever the
// firmware's uptime was then, and a clock that starts over (a restarted firmware) starts it over.
TEST(SimStereoSource, MovingBodiesFollowTheHeadsClockFromTheFirstGrab) {
  const std::string dir = test::makeTempDir("stereo-source-test");
  const auto file = test::writeSceneWithHead(
      dir, "moving.xml",
      "<body name=\"ball\" mocap=\"true\" pos=\"1 0 1.2\"><geom type=\"sphere\" "
      "size=\"0.05\"/></body>",
      "", "<text name=\"trajectory:ball\" data=\"0 1 0 1.2; 1 1 0.5 1.2; 2 1 0 1.2\"/>");
  SimStereoSource source(file, 64, 48, 0.12, CameraModelParams{});
  const MujocoHead& world = source.world();
  int ball = -1;
  for (const SceneObject& o : world.objects())
    if (o.name == "ball") ball = o.id;
  ASSERT_GE(ball, 0);
  const KeyframePath& path = world.motion().movers()[0].path;
  StereoFrame frame;
  for (const double uptime : {412.0, 412.5, 413.0}) {
    source.grab(JointVector::Zero(), uptime, frame);
    EXPECT_LT((world.bodyPosition(ball) - path.position(uptime - 412.0)).norm(), 1e-9) << uptime;
  }
  EXPECT_GT(world.bodyPosition(ball).y(), 0.4) << "at t = 1 s the ball is out at its far end";
  source.grab(JointVector::Zero(), 0.25, frame);  // the firmware restarted
  EXPECT_LT((world.bodyPosition(ball) - path.position(0)).norm(), 1e-9);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smart
