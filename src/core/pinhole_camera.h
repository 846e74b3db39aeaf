// PinholeCamera: intrinsics of an ideal camera (no distortion) and the projections between a
// point in the camera frame and continuous pixel coordinates (pixel (i,j) spans [i,i+1)x[j,j+1)).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace smart {

// Camera frame convention (OpenCV's): +x right, +y down, +z forward along the optical axis.
// Pixel coordinates: u to the right, v down, origin at the top-left corner of the image.
struct PinholeCamera {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;

  // From the vertical field of view (MuJoCo's fovy) and square pixels: fy = (H/2)/tan(fovy/2).
  static PinholeCamera fromVerticalFov(double fovy_rad, int width, int height);
  // From the horizontal field of view, as a camera's data sheet gives it.
  static PinholeCamera fromHorizontalFov(double hfov_rad, int width, int height);

  double horizontalFov() const;
  double verticalFov() const;

  // Projects a point given in the camera frame (z > 0 in front) to pixel coordinates.
  Eigen::Vector2d project(const Eigen::Vector3d& p_camera) const {
    return {cx + fx * p_camera.x() / p_camera.z(), cy + fy * p_camera.y() / p_camera.z()};
  }
  // The unit-depth ray (z = 1) through pixel coordinates (u, v).
  Eigen::Vector3d ray(double u, double v) const { return {(u - cx) / fx, (v - cy) / fy, 1.0}; }
  // Horizontal angle (rad, positive to the right) between the optical axis and the ray through
  // column u: the exact pinhole relation atan((u - cx)/fx), not a linearisation.
  double horizontalAngle(double u) const;
  double verticalAngle(double v) const;
};

}  // namespace smart
