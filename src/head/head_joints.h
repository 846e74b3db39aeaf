// The four joints of the SMART-v1.0 head and the two eyes, shared by every head backend
// (simulation, serial hardware). Joint vectors are radians in the order of HeadJoint.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

namespace smart {

enum class HeadJoint : int { NeckPan = 0, NeckTilt = 1, LeftEyePan = 2, RightEyePan = 3 };
inline constexpr int kHeadJointCount = 4;
// Joint and actuator names in the MJCF model, in HeadJoint order.
inline constexpr std::array<std::string_view, kHeadJointCount> kHeadJointNames = {
    "neck_pan", "neck_tilt", "left_eye_pan", "right_eye_pan"};

using JointVector = Eigen::Vector4d;

enum class Eye : int { Left = 0, Right = 1 };
inline constexpr std::array<std::string_view, 2> kEyeNames = {"left", "right"};
// The index in a JointVector of an eye's pan joint.
inline constexpr int eyePanJoint(Eye e) {
  return static_cast<int>(e == Eye::Left ? HeadJoint::LeftEyePan : HeadJoint::RightEyePan);
}
// The fastest pan (rad/s) at joint velocities v: either eye's line of sight (its pan with the
// neck's) or the neck's own.
inline double gazePanSpeedRadS(const JointVector& v) {
  const double pan = v[static_cast<int>(HeadJoint::NeckPan)];
  return std::max({std::abs(pan + v[eyePanJoint(Eye::Left)]),
                   std::abs(pan + v[eyePanJoint(Eye::Right)]), std::abs(pan)});
}
// How fast the faster eye's line of sight turns (rad/s) at joint velocities v: each eye's pan
// with the neck's, or the neck's tilt, which turns both.
inline double gazeSpeedRadS(const JointVector& v) {
  const double pan = v[static_cast<int>(HeadJoint::NeckPan)];
  return std::max({std::abs(pan + v[eyePanJoint(Eye::Left)]),
                   std::abs(pan + v[eyePanJoint(Eye::Right)]),
                   std::abs(v[static_cast<int>(HeadJoint::NeckTilt)])});
}
// Camera names in the MJCF model.
inline constexpr std::array<std::string_view, 2> kEyeCameraNames = {"left_eye", "right_eye"};

inline std::optional<HeadJoint> headJointFromName(std::string_view name) {
  for (int i = 0; i < kHeadJointCount; ++i)
    if (kHeadJointNames[i] == name) return static_cast<HeadJoint>(i);
  return std::nullopt;
}

// "neck_pan, neck_tilt, left_eye_pan, right_eye_pan": for error messages.
std::string headJointNameList();

// Parses "NP,NT,LP,RP" (four radians) or "name=rad,name=rad,..." (unnamed joints are 0).
// Throws SmartError naming the unknown joint or the malformed number.
JointVector parseJointVector(std::string_view text);

}  // namespace smart
