#include "head/head_kinematics.h"

namespace smart {

Eigen::Isometry3d HeadKinematics::baseTcamera(Eye eye, const JointVector& q) const {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  const bool left = eye == Eye::Left;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(AngleAxisd(q[static_cast<int>(HeadJoint::NeckPan)], Vector3d::UnitZ()));
  t.translate(geometry_.tilt_offset);
  t.rotate(AngleAxisd(q[static_cast<int>(HeadJoint::NeckTilt)], Vector3d::UnitY()));
  t.translate(left ? geometry_.left_eye_offset : geometry_.right_eye_offset);
  t.rotate(AngleAxisd(q[static_cast<int>(left ? HeadJoint::LeftEyePan : HeadJoint::RightEyePan)],
                      Vector3d::UnitZ()));
  // Eye body (x forward, y left, z up) -> camera (x right, y down, z forward).
  Eigen::Matrix3d body_R_camera;
  body_R_camera << 0, 0, 1,  //
      -1, 0, 0,              //
      0, -1, 0;
  t.rotate(body_R_camera);
  return t;
}

}  // namespace smart
