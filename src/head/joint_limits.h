// JointLimits: the range and speed of each head joint, and the one check every backend makes
// before a target leaves the program (a command beyond a limit is never sent).
#pragma once

#include <cmath>

#include "head/head_joints.h"

namespace smart {

struct JointLimits {
  JointVector lower = JointVector::Constant(-M_PI);
  JointVector upper = JointVector::Constant(M_PI);
  JointVector velocity = JointVector::Constant(1.0);  // rad/s
  bool contains(const JointVector& q) const {
    return (q.array() >= lower.array()).all() && (q.array() <= upper.array()).all();
  }
  JointVector clamp(const JointVector& q) const { return q.cwiseMax(lower).cwiseMin(upper); }
  // Throws SmartError "joint NAME: target X rad is outside its range [LO, HI]" for the first
  // joint whose target is not finite or outside its range (with a 1e-9 rad tolerance).
  void requireWithin(const JointVector& targets) const;
};

}  // namespace smart
