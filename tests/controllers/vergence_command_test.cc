// vergenceTargets: each eye turns by its aimed point's exact pinhole angle, the tilt centres the
// master's view, and the eyes take off what the lagging neck has still to turn.
#include "controllers/vergence_command.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/test_camera.h"

namespace smart {
namespace {

using test::camera320;

TEST(VergenceTargets, PointsOnTheAxesLeaveTheJointsWhereTheyAre) {
  const JointVector q(0.1, -0.05, 0.03, -0.02);
  const cv::Point2d at[2] = {{159.5, 119.5}, {159.5, 119.5}};
  const JointVector t = vergenceTargets(camera320(), q, at, Eye::Left, q[0]);
  EXPECT_TRUE(t.isApprox(q, 1e-12)) << t.transpose();
}

TEST(VergenceTargets, EachEyeTurnsByItsOwnExactAngle) {
  const PinholeCamera cam = camera320();
  const JointVector q = JointVector::Zero();
  // Left eye's point 100 px right of centre, right eye's 40 px left, master's 30 px below.
  const cv::Point2d at[2] = {{259.5, 149.5}, {119.5, 119.5}};
  const JointVector t = vergenceTargets(cam, q, at, Eye::Left, 0);
  EXPECT_NEAR(t[2], -std::atan(100 / cam.fx), 1e-12) << "pan is positive to the left";
  EXPECT_NEAR(t[3], std::atan(40 / cam.fx), 1e-12);
  EXPECT_NEAR(t[1], std::atan(30 / cam.fy), 1e-12) << "tilt is positive down";
  const JointVector r = vergenceTargets(cam, q, at, Eye::Right, 0);
  EXPECT_NEAR(r[1], 0, 1e-12) << "the right eye's point is on its row";
}

TEST(VergenceTargets, TheEyesTakeOffWhatTheNeckHasStillToTurn) {
  const JointVector q(0.0, 0, 0.2, 0.2);
  const cv::Point2d at[2] = {{159.5, 119.5}, {159.5, 119.5}};
  const JointVector t = vergenceTargets(camera320(), q, at, Eye::Left, 0.15);
  EXPECT_EQ(t[0], 0.15);
  EXPECT_NEAR(t[2], 0.05, 1e-12);
  EXPECT_NEAR(t[3], 0.05, 1e-12);
}

}  // namespace
}  // namespace smart
