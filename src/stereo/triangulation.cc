#include "stereo/triangulation.h"

#include <cmath>

namespace smart {

TopViewPoint triangulateTopView(double a, double b, double s) {
  TopViewPoint p;
  // Eq. 8: y = tan(a) (x - s);  Eq. 9: y = tan(b) x;  Eq. 10: y = tan(a) tan(b) s / (tan(a) -
  // tan(b)). Written with cotangents, y = s / (cot b - cot a), which is the same and stays finite
  // when a line of sight is at 90 degrees.
  const double cot_a = std::cos(a) / std::sin(a), cot_b = std::cos(b) / std::sin(b);
  const double denominator = cot_b - cot_a;
  if (!(std::sin(a) > 0 && std::sin(b) > 0) || !(denominator > 1e-12)) return p;
  p.y = s / denominator;
  p.x = p.y * cot_b;
  // Fig. 9: case 1 (a, b > 90): x' = |y / tan b| + s/2; case 3 (a, b < 90): x'' = |y / tan b| -
  // s/2; case 2 (between the eyes) the paper takes the distance as about y. All three are the
  // exact distance from the midpoint, sqrt((x - s/2)^2 + y^2), which we use in every case.
  p.fig9_case = (a > M_PI_2 && b > M_PI_2) ? 1 : (a < M_PI_2 && b < M_PI_2) ? 3 : 2;
  p.distance = std::hypot(p.x - 0.5 * s, p.y);
  p.valid = p.y > 0;
  return p;
}

StereoPoint triangulateLandmark(const HeadKinematics& kinematics, const JointVector& q,
                                const PinholeCamera& camera, const Eigen::Vector2d& uv_left,
                                const Eigen::Vector2d& uv_right) {
  StereoPoint out;
  // Work in the tilt link's frame (x forward, y left, z up): the eyes pan about its z, so both
  // lines of sight lie in its x-y plane once the landmark is centred vertically.
  const HeadGeometry& g = kinematics.geometry();
  const double s = (g.left_eye_offset - g.right_eye_offset).norm();
  const double psi_l =
      q[static_cast<int>(HeadJoint::LeftEyePan)] - camera.horizontalAngle(uv_left.x());
  const double psi_r =
      q[static_cast<int>(HeadJoint::RightEyePan)] - camera.horizontalAngle(uv_right.x());
  // The baseline runs along -y (left -> right); a heading psi (from +x, positive left) is
  // 90 deg + psi from it.
  out.top_view = triangulateTopView(M_PI_2 + psi_r, M_PI_2 + psi_l, s);
  if (!out.top_view.valid) return out;
  // Height above the visual plane from the left ray's elevation.
  const double xn = (uv_left.x() - camera.cx) / camera.fx,
               yn = (uv_left.y() - camera.cy) / camera.fy;
  const double range_l = std::hypot(out.top_view.x, out.top_view.y);
  const double height = -range_l * yn / std::sqrt(1.0 + xn * xn);
  const Eigen::Vector3d in_tilt =
      g.left_eye_offset + Eigen::Vector3d(out.top_view.y, -out.top_view.x, height);
  out.depth_m = std::hypot(out.top_view.distance, height);
  // Tilt link -> base: neck pan, the tilt axis offset, neck tilt.
  const Eigen::Isometry3d base_T_tilt =
      Eigen::Isometry3d(
          Eigen::AngleAxisd(q[static_cast<int>(HeadJoint::NeckPan)], Eigen::Vector3d::UnitZ())) *
      Eigen::Translation3d(g.tilt_offset) *
      Eigen::AngleAxisd(q[static_cast<int>(HeadJoint::NeckTilt)], Eigen::Vector3d::UnitY());
  out.base_point = base_T_tilt * in_tilt;
  out.valid = true;
  return out;
}

EpipolarSegment epipolarSegment(const HeadKinematics& kinematics, const JointVector& q,
                                const PinholeCamera& camera, Eye master,
                                const Eigen::Vector2d& index_px, double near_m, double far_m) {
  const Eye slave = master == Eye::Left ? Eye::Right : Eye::Left;
  const Eigen::Isometry3d slave_T_master =
      kinematics.baseTcamera(slave, q).inverse() * kinematics.baseTcamera(master, q);
  const Eigen::Vector3d ray = camera.ray(index_px.x() + 0.5, index_px.y() + 0.5);
  EpipolarSegment seg;
  const Eigen::Vector3d near = slave_T_master * (near_m * ray),
                        far = slave_T_master * (far_m * ray);
  if (near.z() <= 1e-3 || far.z() <= 1e-3) return seg;
  const Eigen::Vector2d half(0.5, 0.5);
  seg.near_px = camera.project(near) - half;
  seg.far_px = camera.project(far) - half;
  seg.valid = true;
  return seg;
}

}  // namespace smart
