// The firmware's constants (generated header) agree with models/smart_head.xml as MujocoHead
// reads it, and SerialHead's limits lie inside the model's ranges.
#include <gtest/gtest.h>

#include <cmath>

#include "core/image_io.h"
#include "serial_head.h"
#include "sim/mujoco_head.h"
#include "smart_board.h"
#include "smart_head_constants.h"

namespace smart {
namespace {

TEST(HeadConstants, MatchTheModel) {
  MujocoHead head(headModelFile());
  EXPECT_EQ(SMART_HEAD_COUNTS_PER_REV, std::lround(head.encoderCountsPerRevolution()));
  const long lower[4] = SMART_HEAD_LOWER_LIMIT_COUNTS;
  const long upper[4] = SMART_HEAD_UPPER_LIMIT_COUNTS;
  const double per_rad = head.encoderCountsPerRevolution() / (2 * M_PI);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(lower[j], head.lowerLimits()[j] * per_rad, 1.0) << kHeadJointNames[j];
    EXPECT_NEAR(upper[j], head.upperLimits()[j] * per_rad, 1.0) << kHeadJointNames[j];
    EXPECT_GE(lower[j] / per_rad, head.lowerLimits()[j]);
    EXPECT_LE(upper[j] / per_rad, head.upperLimits()[j]);
  }
}

TEST(HeadConstants, SerialLimitsInsideModelRanges) {
  MujocoHead head(headModelFile());
  const JointLimits l = firmwareJointLimits();
  for (int j = 0; j < 4; ++j) {
    EXPECT_GE(l.lower[j], head.lowerLimits()[j]);
    EXPECT_LE(l.upper[j], head.upperLimits()[j]);
    EXPECT_GT(l.velocity[j], 0);
    EXPECT_LE(l.velocity[j], head.velocityLimits()[j] + 1e-9);
  }
}

TEST(TiltSensor, AdcToAngle) {
  // 2.5 V (ADC 512) is level; 1.953 V (ADC 400) reads -0.547 g: pitched down 33 degrees.
  EXPECT_NEAR(tiltAngleFromAdc(512), 0.0, 1e-9);
  EXPECT_NEAR(tiltAngleFromAdc(400), std::asin((2500 - 400 * 5000.0 / 1024) / 1000), 1e-9);
  EXPECT_NEAR(tiltAngleFromAdc(0), M_PI / 2, 1e-9);  // beyond 1 g is clamped, not NaN
  EXPECT_GT(tiltAngleFromAdc(400), 0);  // lower voltage: head pitched down (positive tilt)
}

}  // namespace
}  // namespace smart
