// Joint-vector parsing and encoder calibration.
#include "head/head_joints.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "head/encoder.h"

namespace smart {
namespace {

TEST(HeadJoints, ParsesPositionalAndNamedForms) {
  EXPECT_TRUE(parseJointVector("0.1,-0.2,0.3,-0.4").isApprox(JointVector(0.1, -0.2, 0.3, -0.4)));
  EXPECT_TRUE(parseJointVector("right_eye_pan=-0.05, neck_tilt=0.2")
                  .isApprox(JointVector(0, 0.2, 0, -0.05)));
}

TEST(HeadJoints, NamesTheBadPart) {
  EXPECT_THROW(parseJointVector("0.1,0.2"), SmartError);
  try {
    parseJointVector("jaw=0.1");
    FAIL();
  } catch (const SmartError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("unknown joint 'jaw'"));
  }
  try {
    parseJointVector("0.1,abc,0,0");
    FAIL();
  } catch (const SmartError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'abc' for neck_tilt is not a number"));
  }
}

TEST(EncoderCalibration, RoundTripsWithinHalfACount) {
  EncoderCalibration cal;
  cal.counts_per_revolution = 100000;
  cal.zero_offset = CountVector(10, -20, 0, 5);
  const JointVector q(0.5, -0.25, 0.01, -0.7);
  const JointVector back = cal.toRadians(cal.toCounts(q));
  EXPECT_LT((back - q).cwiseAbs().maxCoeff(), 0.5 * 2 * M_PI / 100000 + 1e-12);
  EXPECT_EQ(cal.toCounts(HeadJoint::NeckPan, 2 * M_PI), 100010);
}

}  // namespace
}  // namespace smart
