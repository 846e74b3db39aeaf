#include "core/pinhole_camera.h"

#include <cmath>

#include "core/error.h"

namespace smart {

PinholeCamera PinholeCamera::fromVerticalFov(double fovy_rad, int width, int height) {
  require(width > 0 && height > 0, "camera size must be positive, got " + std::to_string(width) +
                                       "x" + std::to_string(height));
  require(fovy_rad > 0 && fovy_rad < M_PI, "camera fovy must be in (0, 180) degrees");
  PinholeCamera c;
  c.width = width;
  c.height = height;
  c.fy = 0.5 * height / std::tan(0.5 * fovy_rad);
  c.fx = c.fy;
  c.cx = 0.5 * width;
  c.cy = 0.5 * height;
  return c;
}

PinholeCamera PinholeCamera::fromHorizontalFov(double hfov_rad, int width, int height) {
  require(hfov_rad > 0 && hfov_rad < M_PI, "camera hfov must be in (0, 180) degrees");
  const double fx = 0.5 * width / std::tan(0.5 * hfov_rad);
  return fromVerticalFov(2.0 * std::atan(0.5 * height / fx), width, height);
}

double PinholeCamera::horizontalFov() const { return 2.0 * std::atan(0.5 * width / fx); }
double PinholeCamera::verticalFov() const { return 2.0 * std::atan(0.5 * height / fy); }
double PinholeCamera::horizontalAngle(double u) const { return std::atan((u - cx) / fx); }
double PinholeCamera::verticalAngle(double v) const { return std::atan((v - cy) / fy); }

}  // namespace smart
