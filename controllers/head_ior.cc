#include "controllers/head_ior.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "stereo/landmark_selector.h"

namespace smart {

void HeadIor::expire(double now) {
  std::erase_if(places_, [&](const IorPlace& p) { return p.expires <= now; });
}

void HeadIor::relieve() {
  const size_t before = places_.size();
  std::erase_if(places_, [](const IorPlace& p) { return std::isfinite(p.expires); });
  if (places_.size() == before && !places_.empty()) places_.erase(places_.begin());
}

void HeadIor::inhibit(ScanPath& scan, Eye eye, const JointVector& q,
                      const PinholeCamera& camera) const {
  for (const IorPlace& p : places_) {
    const auto px = projectToEye(kinematics_, camera, eye, q, p.base_point);
    if (px) scan.inhibit(*px, camera.fx * std::tan(p.angular_radius));
  }
}

const IorPlace* HeadIor::fixatedRegionAt(Eye eye, const JointVector& q,
                                         const Eigen::Vector3d& point) const {
  const Eigen::Vector3d from = kinematics_.baseTcamera(eye, q).translation();
  for (const IorPlace& r : places_)
    if (r.fixation >= 0 && liesInFixatedRegion(from, point, r.base_point, r.angular_radius,
                                               params_.return_depth_ratio))
      return &r;
  return nullptr;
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

std::optional<cv::Point2d> projectToEye(const HeadKinematics& kinematics,
                                        const PinholeCamera& camera, Eye eye, const JointVector& q,
                                        const Eigen::Vector3d& point) {
  const Eigen::Vector3d pc = kinematics.baseTcamera(eye, q).inverse() * point;
  if (pc.z() <= 0.05) return std::nullopt;
  return toIndexPixel(camera.project(pc));
}

Eigen::Vector3d pointAlongSight(const HeadKinematics& kinematics, const PinholeCamera& camera,
                                Eye eye, const JointVector& q, cv::Point2d index_px,
                                double distance) {
  const Eigen::Vector2d uv = toContinuousPixel(index_px);
  const Eigen::Vector3d ray = camera.ray(uv.x(), uv.y()).normalized();
  return kinematics.baseTcamera(eye, q) * (distance * ray);
}

}  // namespace smart
