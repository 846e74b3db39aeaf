#include "head/joint_limits.h"

#include <string>

#include "core/error.h"

namespace smart {

void JointLimits::requireWithin(const JointVector& targets) const {
  for (int i = 0; i < kHeadJointCount; ++i)
    if (!std::isfinite(targets[i]) || targets[i] < lower[i] - 1e-9 || targets[i] > upper[i] + 1e-9)
      throw SmartError("joint " + std::string(kHeadJointNames[i]) + ": target " +
                       std::to_string(targets[i]) + " rad is outside its range [" +
                       std::to_string(lower[i]) + ", " + std::to_string(upper[i]) + "]");
}

}  // namespace smart
