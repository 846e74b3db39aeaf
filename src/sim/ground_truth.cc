#include "sim/ground_truth.h"

#include <mujoco/mujoco.h>

#include <cmath>

#include "core/error.h"

namespace smart {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// Horizontal angle (camera x/z) of a world point seen from a camera, radians.
double horizontalAngleOf(const Eigen::Isometry3d& world_T_camera, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p = world_T_camera.inverse() * p_world;
  return std::atan2(p.x(), p.z());
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

AxisHit castRay(const MujocoHead& head, const Eigen::Vector3d& origin,
                const Eigen::Vector3d& axis) {
  mjtNum pnt[3] = {origin.x(), origin.y(), origin.z()}, vec[3] = {axis.x(), axis.y(), axis.z()};
  int geom = -1;
  // The head's own geoms lie behind the optical centres; exclude the head base's tree anyway.
  const mjtNum distance = mj_ray(head.model(), head.data(), pnt, vec, nullptr, 1, -1, &geom);
  AxisHit hit;
  if (geom < 0 || distance < 0) return hit;
  hit.hit = true;
  hit.geom = geom;
  hit.point = origin + distance * axis;
  hit.object = head.objectOfBody(head.model()->geom_bodyid[geom]);
  return hit;
}

}  // namespace

AxisHit castOpticalAxis(const MujocoHead& head, Eye eye) {
  const Eigen::Isometry3d pose = head.cameraPose(eye);
  return castRay(head, pose.translation(), pose.linear().col(2));
}

AxisHit castPixelRay(const MujocoHead& head, Eye eye, int width, int height, double x, double y) {
  return castCameraRay(head, eye, head.cameraIntrinsics(eye, width, height).ray(x + 0.5, y + 0.5));
}

AxisHit castCameraRay(const MujocoHead& head, Eye eye, const Eigen::Vector3d& ray_camera) {
  const Eigen::Isometry3d pose = head.cameraPose(eye);
  return castRay(head, pose.translation(), (pose.linear() * ray_camera).normalized());
}

std::string worldSurfaceOf(const MujocoHead& head, const AxisHit& hit) {
  if (!hit.hit || hit.geom < 0) return "sky";
  const char* name = mj_id2name(head.model(), mjOBJ_GEOM, hit.geom);
  const std::string n = name ? name : "";
  if (n == "floor" || n == "ground") return "floor";
  if (n == "back_wall") return "wall";
  if (n.starts_with("pillar")) return "pillar";
  return "other";
}

FixationTruth fixationTruth(const MujocoHead& head) {
  FixationTruth t;
  const Eigen::Isometry3d left = head.cameraPose(Eye::Left), right = head.cameraPose(Eye::Right);
  const AxisHit hit_l = castOpticalAxis(head, Eye::Left), hit_r = castOpticalAxis(head, Eye::Right);
  if (hit_l.object) {
    t.object = hit_l.object->name;
    t.object_class = hit_l.object->object_class;
  }
  const Eigen::Vector3d mid = 0.5 * (left.translation() + right.translation());
  if (hit_l.hit) t.depth_m = (hit_l.point - mid).norm();
  if (hit_l.hit && hit_r.hit)
    t.vergence_error_deg = 0.5 * kDeg *
                           (std::abs(horizontalAngleOf(left, hit_r.point)) +
                            std::abs(horizontalAngleOf(right, hit_l.point)));
  if (hit_l.object) {
    const mjtNum* c = head.data()->xpos + 3 * hit_l.object->id;
    const Eigen::Vector3d centre(c[0], c[1], c[2]);
    t.pointing_error_deg[0] =
        kDeg * angleBetween(left.linear().col(2), centre - left.translation());
    t.pointing_error_deg[1] =
        kDeg * angleBetween(right.linear().col(2), centre - right.translation());
  }
  return t;
}

std::string objectClassAt(const EyeImage& eye, const MujocoHead& head, double x, double y) {
  require(eye.segmentation.type() == CV_16UC1,
          "objectClassAt: the eye image has no segmentation (render with kRenderSegmentation)");
  const int col = static_cast<int>(std::lround(x)), row = static_cast<int>(std::lround(y));
  if (col < 0 || row < 0 || col >= eye.segmentation.cols || row >= eye.segmentation.rows) return "";
  const int id = eye.segmentation.at<uint16_t>(row, col);
  for (const SceneObject& o : head.objects())
    if (o.id == id) return o.object_class;
  return "";
}

}  // namespace smart
