// Depth by triangulation of a verged landmark (paper section 3.2, Eqs. 8-10, Fig. 9): from the
// two lines of sight in the head's visual plane to the distance from the eyes' midpoint.
// Inputs: eye pan angles and the landmark's sub-pixel position in each eye; output: StereoPoint.
#pragma once

#include <Eigen/Core>

#include "core/pinhole_camera.h"
#include "head/head_kinematics.h"

namespace smart {

// Top view of Fig. 8: the left camera at the origin, the right camera at (s, 0), y forward.
// a: angle of the right camera's line of sight, b: the left camera's, both measured at the camera
// from the baseline direction left -> right (90 degrees = straight ahead).
struct TopViewPoint {
  double x = 0, y = 0;  // the landmark (Eqs. 8-10)
  double distance = 0;  // from the midpoint (s/2, 0): the three cases of Fig. 9, exactly
  int fig9_case = 0;    // 1: a, b > 90 deg; 2: a > 90 > b (between the eyes); 3: a, b < 90 deg
  bool valid = false;   // false when the lines of sight do not meet in front of the cameras
};
TopViewPoint triangulateTopView(double a_rad, double b_rad, double baseline_m);

struct StereoPoint {
  double depth_m = 0;  // midpoint of the optical centres -> landmark
  Eigen::Vector3d base_point = Eigen::Vector3d::Zero();  // in the head-base frame
  TopViewPoint top_view;
  bool valid = false;
};

// The landmark seen at uv_left / uv_right (pixels) by eyes at joint angles q. The horizontal
// angle of each line of sight is the eye's pan plus the exact pinhole angle atan((u - cx) / fx),
// not the paper's linear pixel-to-encoder mapping (Eqs. 5-7; see docs/STEREO.md).
StereoPoint triangulateLandmark(const HeadKinematics& kinematics, const JointVector& q,
                                const PinholeCamera& camera, const Eigen::Vector2d& uv_left,
                                const Eigen::Vector2d& uv_right);

// Stereo saliency (section 2.4): S * exp(-z / tau), so near landmarks pop out.
// The epipolar segment: where the points on the master's line of sight through index_px (pixel
// centres at integers), from depth near_m to far_m along its optical axis, appear in the other
// eye. Invalid when a point falls behind the other camera.
struct EpipolarSegment {
  Eigen::Vector2d near_px = Eigen::Vector2d::Zero(), far_px = Eigen::Vector2d::Zero();  // index px
  bool valid = false;
};
EpipolarSegment epipolarSegment(const HeadKinematics& kinematics, const JointVector& q,
                                const PinholeCamera& camera, Eye master,
                                const Eigen::Vector2d& index_px, double near_m, double far_m);

inline double stereoSaliency(double saliency, double depth_m, double tau_m) {
  return saliency * std::exp(-depth_m / tau_m);
}

}  // namespace smart
