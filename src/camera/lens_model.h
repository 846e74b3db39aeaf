// LensModel: a real lens as OpenCV models it (pinhole intrinsics + Brown-Conrady distortion):
// camera-frame point -> distorted pixel and back, with conversions to and from OpenCV's K and D.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>

#include "core/pinhole_camera.h"

namespace smart {

// Brown-Conrady coefficients with OpenCV's formula and meaning (k radial, p tangential):
//   r^2 = x^2 + y^2,  radial = 1 + k1 r^2 + k2 r^4 + k3 r^6
//   x_d = x radial + 2 p1 x y + p2 (r^2 + 2 x^2),  y_d = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y
struct LensDistortion {
  double k1 = 0, k2 = 0, k3 = 0, p1 = 0, p2 = 0;
  bool isZero() const;
};

struct LensModel {
  PinholeCamera pinhole;      // fx, fy, cx, cy of the distorted camera, continuous convention
  LensDistortion distortion;  // Brown-Conrady, OpenCV's formula and coefficient meaning

  // Normalised ideal (x, y) = X/Z, Y/Z -> normalised distorted coordinates (closed form).
  Eigen::Vector2d distortNormalized(const Eigen::Vector2d& xy) const;
  // d(distorted)/d(ideal) at the normalised ideal point xy (what Newton's method and the fold
  // check use).
  Eigen::Matrix2d distortionJacobian(const Eigen::Vector2d& xy) const;
  // Inverse of distortNormalized: Newton's method from the distorted point, converged to 1e-12
  // (residual in normalised units); throws SmartError if it does not converge.
  Eigen::Vector2d undistortNormalized(const Eigen::Vector2d& xy_distorted) const;
  // Point in the camera frame (z > 0) -> distorted pixel, continuous convention.
  Eigen::Vector2d project(const Eigen::Vector3d& p_camera) const;
  // Distorted pixel (continuous convention) -> ideal ray, z = 1.
  Eigen::Vector3d ray(double u, double v) const;

  cv::Matx33d opencvK() const;  // OpenCV convention: pixel centres at integers (cx - 0.5)
  cv::Mat opencvD() const;      // 1x5 CV_64F: k1 k2 p1 p2 k3
  // From OpenCV's K (integer pixel centres) and D: 1x4, 1x5 (k3), or 1x8 with k4..k6 = 0 (either
  // orientation); any other size, a skewed K or k4..k6 != 0 is refused with a SmartError.
  static LensModel fromOpenCv(const cv::Matx33d& K, const cv::Mat& D, int width, int height);
};

// Refuses (SmartError naming `what`, e.g. "camera.right.k1") a distortion that folds the image:
// the radial map r (1 + k1 r^2 + k2 r^4 + k3 r^6) not strictly increasing up to the largest
// radius the image needs, the Jacobian of the full map not positive, or undistortion not
// converging, checked densely along the image border and both diagonals.
void requireUnfolded(const LensModel& lens, const std::string& what);

}  // namespace smart
