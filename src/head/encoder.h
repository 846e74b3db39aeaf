// Encoder calibration: joint angle (rad) <-> motor encoder counts, from the counts per output
// revolution (models/smart_head.xml, smart_encoder_counts_per_rev) and a zero offset per joint.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

#include "head/head_joints.h"

namespace smart {

using CountVector = Eigen::Matrix<int32_t, kHeadJointCount, 1>;

struct EncoderCalibration {
  double counts_per_revolution = 100000;
  CountVector zero_offset = CountVector::Zero();  // counts at 0 rad (set from the tilt sensor)

  int32_t toCounts(HeadJoint j, double radians) const {
    return static_cast<int32_t>(std::lround(radians * counts_per_revolution / (2 * M_PI))) +
           zero_offset[static_cast<int>(j)];
  }
  double toRadians(HeadJoint j, int32_t counts) const {
    return (counts - zero_offset[static_cast<int>(j)]) * (2 * M_PI) / counts_per_revolution;
  }
  CountVector toCounts(const JointVector& q) const {
    CountVector c;
    for (int i = 0; i < kHeadJointCount; ++i) c[i] = toCounts(static_cast<HeadJoint>(i), q[i]);
    return c;
  }
  JointVector toRadians(const CountVector& c) const {
    JointVector q;
    for (int i = 0; i < kHeadJointCount; ++i) q[i] = toRadians(static_cast<HeadJoint>(i), c[i]);
    return q;
  }
};

}  // namespace smart
