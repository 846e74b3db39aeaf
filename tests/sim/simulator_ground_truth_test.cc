// SimulatorGroundTruth on a tiny scene: a card filling the view ahead, a ball behind the head and
// a box to its left. What the axes and a pixel hit, the fixation's depth, what each eye sees.
#include "sim/simulator_ground_truth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/egl_context.h"
#include "sim/ground_truth.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

class SimulatorGroundTruthTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::makeTempDir("simulator-ground-truth-test");
    scene_ = test::writeSceneWithHead(
        dir_, "card_and_ball.xml",
        "<body name='card_big' pos='2 0 1.2'><geom type='box' size='0.05 3 3' "
        "rgba='0.2 0.4 0.8 1'/></body>\n"
        "<body name='ball_behind' pos='-3 0 1.2'><geom type='sphere' size='0.1' "
        "rgba='1 0 0 1'/></body>\n"
        "<body name='box_aside' pos='0 3 1.2'><geom type='box' size='0.5 0.05 0.5' "
        "rgba='0 1 0 1'/></body>");
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static inline std::filesystem::path dir_, scene_;
};

TEST_F(SimulatorGroundTruthTest, TellsWhatTheAxesAndPixelsHit) {
  sharedEglContext();
  MujocoHead world(scene_);
  SimulatedCameras cameras(world, 160, 120, CameraModelParams{});
  SimulatorGroundTruth truth(world, cameras);
  EXPECT_EQ(truth.objectOnAxis(Eye::Left), "card_big");
  EXPECT_EQ(truth.objectOnAxis(Eye::Right), "card_big");
  EXPECT_EQ(truth.objectAt(Eye::Right, 80, 60), "card_big");
  EXPECT_EQ(truth.objectAt(Eye::Left, 0, 0), "card_big");

  const FixationTruth f = truth.fixation();
  const FixationTruth direct = fixationTruth(world);
  EXPECT_EQ(f.object, "card_big");
  EXPECT_EQ(f.object_class, "card");
  EXPECT_EQ(f.depth_m, direct.depth_m);
  // Pose zero: the left axis runs along +x and meets the card's face at x = 1.95.
  const Eigen::Vector3d left = world.cameraPose(Eye::Left).translation();
  const Eigen::Vector3d mid = 0.5 * (left + world.cameraPose(Eye::Right).translation());
  const Eigen::Vector3d axis = world.cameraPose(Eye::Left).linear().col(2);
  const Eigen::Vector3d hit = left + (1.95 - left.x()) / axis.x() * axis;
  EXPECT_NEAR(f.depth_m, (hit - mid).norm(), 1e-6);
  EXPECT_TRUE(std::isfinite(f.vergence_error_deg));
  EXPECT_TRUE(std::isfinite(f.pointing_error_deg[0]));
}

TEST_F(SimulatorGroundTruthTest, SeesOnlyWhatIsInTheImage) {
  sharedEglContext();
  MujocoHead world(scene_);
  SimulatedCameras cameras(world, 160, 120, CameraModelParams{});
  SimulatorGroundTruth truth(world, cameras);
  EXPECT_TRUE(truth.objectInView(Eye::Right, "card_big"));
  EXPECT_TRUE(truth.objectInView(Eye::Left, "card_big"));
  EXPECT_FALSE(truth.objectInView(Eye::Right, "ball_behind"));
  EXPECT_FALSE(truth.objectInView(Eye::Right, ""));
  EXPECT_FALSE(truth.objectInView(Eye::Right, "no_such_object"));
  EXPECT_FALSE(truth.objectInView(Eye::Right, "box_aside"));
  // The truth follows the world's pose: with the neck turned left, the box is on the axes.
  world.setPose(JointVector(1.5, 0, 0, 0));
  EXPECT_TRUE(truth.objectInView(Eye::Right, "box_aside"));
  EXPECT_EQ(truth.objectOnAxis(Eye::Left), "box_aside");
}

}  // namespace
}  // namespace smart
