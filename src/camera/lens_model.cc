#include "camera/lens_model.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace smart {
namespace {

std::string lensNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string lensCoefficients(const LensDistortion& d) {
  return "(k1 " + lensNumber(d.k1) + ", k2 " + lensNumber(d.k2) + ", k3 " + lensNumber(d.k3) +
         ", p1 " + lensNumber(d.p1) + ", p2 " + lensNumber(d.p2) + ")";
}

// The radial factor 1 + k1 r^2 + k2 r^4 + k3 r^6 and d(r * factor)/dr, the radial map's slope.
double radialFactor(const LensDistortion& d, double r2) {
  return 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
}
double radialSlope(const LensDistortion& d, double r2) {
  return 1.0 + r2 * (3.0 * d.k1 + r2 * (5.0 * d.k2 + r2 * 7.0 * d.k3));
}

constexpr double kUndistortTolerance = 1e-12;
constexpr int kUndistortIterations = 100;

}  // namespace

bool LensDistortion::isZero() const { return k1 == 0 && k2 == 0 && k3 == 0 && p1 == 0 && p2 == 0; }

Eigen::Vector2d LensModel::distortNormalized(const Eigen::Vector2d& xy) const {
  const LensDistortion& d = distortion;
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = radialFactor(d, r2);
  return {x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x),
          y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y};
}

Eigen::Matrix2d LensModel::distortionJacobian(const Eigen::Vector2d& xy) const {
  const LensDistortion& d = distortion;
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = radialFactor(d, r2);
  const double dradial_dr2 = d.k1 + r2 * (2.0 * d.k2 + r2 * 3.0 * d.k3);
  Eigen::Matrix2d j;
  j(0, 0) = radial + 2.0 * x * x * dradial_dr2 + 2.0 * d.p1 * y + 6.0 * d.p2 * x;
  j(0, 1) = 2.0 * x * y * dradial_dr2 + 2.0 * d.p1 * x + 2.0 * d.p2 * y;
  j(1, 0) = 2.0 * x * y * dradial_dr2 + 2.0 * d.p1 * x + 2.0 * d.p2 * y;
  j(1, 1) = radial + 2.0 * y * y * dradial_dr2 + 6.0 * d.p1 * y + 2.0 * d.p2 * x;
  return j;
}

// Newton's method from the distorted point itself (the solution for zero distortion), with
// step halving whenever a full step would not reduce the residual or would leave the radial
// map's increasing branch (slope and factor positive): past a strong barrel lens's fold the
// polynomial has other roots, mirrored through the axis, which are not the ray.
Eigen::Vector2d LensModel::undistortNormalized(const Eigen::Vector2d& xy_distorted) const {
  if (distortion.isZero()) return xy_distorted;
  const LensDistortion& d = distortion;
  auto on_branch = [&d](const Eigen::Vector2d& p) {
    const double r2 = p.squaredNorm();
    return radialSlope(d, r2) > 0 && radialFactor(d, r2) > 0;
  };
  Eigen::Vector2d xy = xy_distorted;
  for (int k = 0; k < 60 && !on_branch(xy); ++k) xy *= 0.5;
  Eigen::Vector2d residual = distortNormalized(xy) - xy_distorted;
  double error = residual.norm();
  for (int it = 0; it < kUndistortIterations && std::isfinite(error); ++it) {
    if (error <= kUndistortTolerance) return xy;
    const Eigen::Matrix2d j = distortionJacobian(xy);
    if (!(std::abs(j.determinant()) > 1e-300)) break;
    const Eigen::Vector2d step = j.inverse() * residual;
    double scale = 1.0;
    Eigen::Vector2d next = xy - step;
    double next_error = (distortNormalized(next) - xy_distorted).norm();
    while (!(next_error < error && on_branch(next)) && scale > 1e-6) {
      scale *= 0.5;
      next = xy - scale * step;
      next_error = (distortNormalized(next) - xy_distorted).norm();
    }
    if (!(next_error < error && on_branch(next))) break;  // stuck at the fold
    xy = next;
    residual = distortNormalized(xy) - xy_distorted;
    error = residual.norm();
  }
  if (error <= kUndistortTolerance) return xy;
  throw SmartError("lens undistortion did not converge at normalised distorted point (" +
                   lensNumber(xy_distorted.x()) + ", " + lensNumber(xy_distorted.y()) +
                   ") for distortion " + lensCoefficients(distortion) +
                   "; expected a point inside the lens's unfolded image");
}

Eigen::Vector2d LensModel::project(const Eigen::Vector3d& p_camera) const {
  if (!(p_camera.z() > 0)) {
    throw SmartError("LensModel::project: point z must be > 0 (in front of the camera), got " +
                     lensNumber(p_camera.z()));
  }
  const Eigen::Vector2d d =
      distortNormalized({p_camera.x() / p_camera.z(), p_camera.y() / p_camera.z()});
  return {pinhole.cx + pinhole.fx * d.x(), pinhole.cy + pinhole.fy * d.y()};
}

Eigen::Vector3d LensModel::ray(double u, double v) const {
  const Eigen::Vector2d xy =
      undistortNormalized({(u - pinhole.cx) / pinhole.fx, (v - pinhole.cy) / pinhole.fy});
  return {xy.x(), xy.y(), 1.0};
}

cv::Matx33d LensModel::opencvK() const {
  return {pinhole.fx, 0, pinhole.cx - 0.5, 0, pinhole.fy, pinhole.cy - 0.5, 0, 0, 1};
}

cv::Mat LensModel::opencvD() const {
  cv::Mat d(1, 5, CV_64F);
  d.at<double>(0) = distortion.k1;
  d.at<double>(1) = distortion.k2;
  d.at<double>(2) = distortion.p1;
  d.at<double>(3) = distortion.p2;
  d.at<double>(4) = distortion.k3;
  return d;
}

LensModel LensModel::fromOpenCv(const cv::Matx33d& K, const cv::Mat& D, int width, int height) {
  require(width > 0 && height > 0, "lens image size must be positive, got " +
                                       std::to_string(width) + "x" + std::to_string(height));
  require(K(0, 0) > 0 && K(1, 1) > 0, "lens K: fx and fy must be > 0, got " + lensNumber(K(0, 0)) +
                                          " and " + lensNumber(K(1, 1)));
  require(
      K(0, 1) == 0 && K(1, 0) == 0 && K(2, 0) == 0 && K(2, 1) == 0 && K(2, 2) == 1,
      "lens K must be [fx 0 cx; 0 fy cy; 0 0 1] (no skew), got K(0,1) = " + lensNumber(K(0, 1)));
  const int n = static_cast<int>(D.total());
  const bool vector_shape = D.channels() == 1 && (D.rows == 1 || D.cols == 1);
  require(vector_shape && (n == 4 || n == 5 || n == 8),
          "lens D must be 1x4, 1x5 or 1x8 (k1 k2 p1 p2 [k3 [k4 k5 k6 = 0]]), got " +
              std::to_string(D.rows) + "x" + std::to_string(D.cols) + " with " +
              std::to_string(D.channels()) + " channel(s)");
  cv::Mat d;
  D.reshape(1, 1).convertTo(d, CV_64F);
  if (n == 8) {
    require(d.at<double>(5) == 0 && d.at<double>(6) == 0 && d.at<double>(7) == 0,
            "lens D 1x8: k4, k5, k6 must be 0 (the rational model is not supported), got " +
                lensNumber(d.at<double>(5)) + ", " + lensNumber(d.at<double>(6)) + ", " +
                lensNumber(d.at<double>(7)));
  }
  LensModel lens;
  lens.pinhole.width = width;
  lens.pinhole.height = height;
  lens.pinhole.fx = K(0, 0);
  lens.pinhole.fy = K(1, 1);
  lens.pinhole.cx = K(0, 2) + 0.5;
  lens.pinhole.cy = K(1, 2) + 0.5;
  lens.distortion.k1 = d.at<double>(0);
  lens.distortion.k2 = d.at<double>(1);
  lens.distortion.p1 = d.at<double>(2);
  lens.distortion.p2 = d.at<double>(3);
  lens.distortion.k3 = n >= 5 ? d.at<double>(4) : 0.0;
  return lens;
}

void requireUnfolded(const LensModel& lens, const std::string& what) {
  const PinholeCamera& c = lens.pinhole;
  const LensDistortion& d = lens.distortion;
  require(c.width > 0 && c.height > 0 && c.fx > 0 && c.fy > 0,
          what + ": lens needs a positive size and focal length, got " + std::to_string(c.width) +
              "x" + std::to_string(c.height) + ", fx " + lensNumber(c.fx) + ", fy " +
              lensNumber(c.fy));
  require(std::isfinite(d.k1) && std::isfinite(d.k2) && std::isfinite(d.k3) &&
              std::isfinite(d.p1) && std::isfinite(d.p2),
          what + ": lens distortion " + lensCoefficients(d) + " must be finite");
  if (d.isZero()) return;

  // The largest normalised distorted radius the image needs: its farthest corner.
  double rd_needed = 0;
  for (double u : {0.0, double(c.width)}) {
    for (double v : {0.0, double(c.height)}) {
      rd_needed = std::max(rd_needed, std::hypot((u - c.cx) / c.fx, (v - c.cy) / c.fy));
    }
  }
  // Walk the radial map outward until it passes that radius (2 % beyond, for the tangential
  // terms); it must increase strictly all the way.
  const double rd_target = 1.02 * rd_needed;
  constexpr double kStep = 1e-3, kMaxRadius = 30.0;  // 30: a ray 88 degrees off the axis
  double r_needed = -1;
  for (double r = 0; r <= kMaxRadius; r += kStep) {
    const double r2 = r * r;
    if (!(radialSlope(d, r2) > 0) || !(radialFactor(d, r2) > 0)) {
      throw SmartError(what + ": the lens " + lensCoefficients(d) +
                       " folds the image: the radial map r (1 + k1 r^2 + k2 r^4 + k3 r^6) stops "
                       "increasing at normalised radius " +
                       lensNumber(r) + " (distorted " + lensNumber(r * radialFactor(d, r2)) +
                       ") but the image corner needs a distorted radius of " +
                       lensNumber(rd_needed) +
                       "; expected a distortion that is one-to-one over the image (a strong "
                       "negative k1 needs k2 > 0)");
    }
    if (r * radialFactor(d, r2) >= rd_target) {
      r_needed = r;
      break;
    }
  }
  require(r_needed > 0, what + ": the lens " + lensCoefficients(d) +
                            " never reaches the image corner's distorted radius " +
                            lensNumber(rd_needed) + " within 88 degrees of the axis");

  // The full map (tangential terms included), densely along the border and both diagonals:
  // undistortion converges, onto the radial map's increasing branch, where the Jacobian is
  // positive.
  auto check = [&](double u, double v) {
    const Eigen::Vector2d xd((u - c.cx) / c.fx, (v - c.cy) / c.fy);
    Eigen::Vector2d xy;
    try {
      xy = lens.undistortNormalized(xd);
    } catch (const SmartError&) {
      throw SmartError(what + ": the lens " + lensCoefficients(d) +
                       " folds the image: undistortion does not converge at pixel (" +
                       lensNumber(u) + ", " + lensNumber(v) +
                       "); expected a distortion that is one-to-one over the image");
    }
    const double det = lens.distortionJacobian(xy).determinant();
    if (!(det > 0) || xy.norm() > r_needed * 1.05 + 1e-9 ||
        !(radialFactor(d, xy.squaredNorm()) > 0)) {
      throw SmartError(what + ": the lens " + lensCoefficients(d) + " folds the image at pixel (" +
                       lensNumber(u) + ", " + lensNumber(v) +
                       "): the distortion's Jacobian determinant there is " + lensNumber(det) +
                       "; expected a distortion that is one-to-one over the image");
    }
  };
  const double w = c.width, h = c.height;
  for (double u = 0; u <= w; u += 0.5) {
    check(u, 0);
    check(u, h);
  }
  for (double v = 0; v <= h; v += 0.5) {
    check(0, v);
    check(w, v);
  }
  constexpr int kDiagonalSamples = 2000;
  for (int i = 0; i <= kDiagonalSamples; ++i) {
    const double t = double(i) / kDiagonalSamples;
    check(t * w, t * h);
    check(t * w, (1 - t) * h);
  }
}

}  // namespace smart
