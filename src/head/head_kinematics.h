// HeadKinematics: the forward kinematics of the SMART head without MuJoCo: camera poses in the
// head-base frame (fixed to the pedestal) from the four joint angles. Used for IOR kept in head
// coordinates and by backends that have no simulator (the real head).
#pragma once

#include <Eigen/Geometry>

#include "head/head_joints.h"

namespace smart {

// Offsets of the kinematic chain, metres, as in models/smart_head.xml (MujocoHead::geometry()
// reads them from the loaded model). Head-base frame: +x forward, +y left, +z up; neck pan about
// +z, neck tilt about +y (positive pitches down), each eye pan about its own +z.
struct HeadGeometry {
  Eigen::Vector3d tilt_offset{0, 0, 0.08};              // neck-pan link origin -> tilt axis
  Eigen::Vector3d left_eye_offset{0.03, 0.06, 0.06};    // tilt link -> left eye pan axis
  Eigen::Vector3d right_eye_offset{0.03, -0.06, 0.06};  // tilt link -> right eye pan axis
};

class HeadKinematics {
 public:
  explicit HeadKinematics(const HeadGeometry& geometry = {}) : geometry_(geometry) {}
  const HeadGeometry& geometry() const { return geometry_; }

  // Camera frame (x right, y down, z forward: OpenCV) -> head-base frame, at joint angles q.
  Eigen::Isometry3d baseTcamera(Eye eye, const JointVector& q) const;
  // Distance between the optical centres (independent of q: the eyes turn about their centres).
  double baseline() const {
    return (geometry_.left_eye_offset - geometry_.right_eye_offset).norm();
  }

 private:
  HeadGeometry geometry_;
};

}  // namespace smart
