#include "controllers/vergence_command.h"

#include "stereo/landmark_selector.h"

namespace smart {

JointVector vergenceTargets(const PinholeCamera& camera, const JointVector& q,
                            const cv::Point2d (&position)[2], Eye master, double neck_pan_target) {
  JointVector target = q;
  const Eigen::Vector2d uv_l = toContinuousPixel(position[0]),
                        uv_r = toContinuousPixel(position[1]);
  target[2] = q[2] - camera.horizontalAngle(uv_l.x());
  target[3] = q[3] - camera.horizontalAngle(uv_r.x());
  const Eigen::Vector2d uv_m = master == Eye::Left ? uv_l : uv_r;
  target[1] = q[1] + camera.verticalAngle(uv_m.y());
  target[0] = neck_pan_target;
  target[2] -= neck_pan_target - q[0];
  target[3] -= neck_pan_target - q[0];
  return target;
}

}  // namespace smart
