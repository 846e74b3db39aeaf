#include "controllers/convergence.h"

#include <Eigen/Geometry>
#include <cmath>

namespace smart {

bool huntsAcrossZero(std::span<const double> errors_deg, int frames, double pixel_deg) {
  if (frames < 2 || static_cast<int>(errors_deg.size()) < frames) return false;
  bool below = false, above = false;
  for (const double e : errors_deg.last(static_cast<size_t>(frames))) {
    if (!(std::abs(e) < pixel_deg)) return false;
    below |= e < 0;
    above |= e > 0;
  }
  return below && above;
}

bool liesInFixatedRegion(const Eigen::Vector3d& eye, const Eigen::Vector3d& point,
                         const Eigen::Vector3d& region_point, double angular_radius,
                         double depth_ratio) {
  const Eigen::Vector3d to_point = point - eye, to_region = region_point - eye;
  const double d_point = to_point.norm(), d_region = to_region.norm();
  if (!(d_point > 0 && d_region > 0)) return false;
  const double angle = std::atan2(to_point.cross(to_region).norm(), to_point.dot(to_region));
  return angle < angular_radius && std::abs(d_point / d_region - 1) < depth_ratio;
}

}  // namespace smart
