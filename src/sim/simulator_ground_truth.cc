#include "sim/simulator_ground_truth.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

#include "sim/ground_truth.h"

namespace smart {

SimulatorGroundTruth::SimulatorGroundTruth(const MujocoHead& world, SimulatedCameras& cameras)
    : world_(world), cameras_(cameras) {}

FixationTruth SimulatorGroundTruth::fixation() const { return fixationTruth(world_); }

std::string SimulatorGroundTruth::objectOnAxis(Eye eye) const {
  const AxisHit hit = castOpticalAxis(world_, eye);
  return hit.object ? hit.object->name : std::string();
}

std::string SimulatorGroundTruth::objectAt(Eye eye, double x, double y) const {
  // Through the true lens: the pixel (x, y) of the image as delivered (pixel-centre convention).
  const AxisHit hit = castCameraRay(world_, eye, cameras_.ray(eye, x + 0.5, y + 0.5));
  return hit.object ? hit.object->name : std::string();
}

bool SimulatorGroundTruth::objectInView(Eye eye, const std::string& object) {
  if (object.empty()) return false;
  for (const SceneObject& o : world_.objects()) {
    if (o.name != object) continue;
    cameras_.renderSegmentation(eye, scratch_);
    return cv::countNonZero(scratch_.segmentation == o.id) > 0;
  }
  return false;
}

std::optional<ObjectTruth> SimulatorGroundTruth::objectTruth(const std::string& object) const {
  constexpr double kDeg = 180.0 / M_PI;
  for (const SceneObject& o : world_.objects()) {
    if (o.name != object) continue;
    ObjectTruth t;
    t.t = world_.time();
    t.centre = world_.bodyPosition(o.id);
    const Eigen::Isometry3d pose[2] = {world_.cameraPose(Eye::Left), world_.cameraPose(Eye::Right)};
    const Eigen::Vector3d mid = 0.5 * (pose[0].translation() + pose[1].translation());
    const Eigen::Vector3d gaze = (pose[0].linear().col(2) + pose[1].linear().col(2)).normalized();
    // An object of several parts (a figure's torso, head and limbs): the part the gaze is
    // nearest to, by the angle off the cyclopean line of sight to its geom's centre.
    const mjModel* m = world_.model();
    const mjData* data = world_.data();
    double best = INFINITY;
    int parts = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->body_rootid[m->geom_bodyid[g]] != o.id) continue;
      ++parts;
      const Eigen::Vector3d c(data->geom_xpos[3 * g], data->geom_xpos[3 * g + 1],
                              data->geom_xpos[3 * g + 2]);
      const double angle = std::acos(std::clamp((c - mid).normalized().dot(gaze), -1.0, 1.0));
      if (angle < best) {
        best = angle;
        t.centre = c;
      }
    }
    if (parts <= 1) t.centre = world_.bodyPosition(o.id);
    for (int e = 0; e < 2; ++e) {
      const Eigen::Vector3d c = pose[e].inverse() * t.centre;  // x right, y down, z forward
      t.horizontal_deg[e] = kDeg * std::atan2(c.x(), c.z());
      t.vertical_deg[e] = kDeg * std::atan2(c.y(), c.z());
      t.pointing_error_deg[e] = kDeg * std::acos(std::clamp(c.normalized().z(), -1.0, 1.0));
    }
    t.vergence_error_deg = t.horizontal_deg[0] - t.horizontal_deg[1];
    // Azimuth and elevation in the head base's frame (+x forward, +y left, +z up).
    const Eigen::Isometry3d base = world_.worldTbase();
    t.distance_m = (t.centre - mid).norm();
    const Eigen::Vector3d d = base.linear().transpose() * (t.centre - mid);
    const Eigen::Vector3d g = base.linear().transpose() * gaze;
    t.azimuth_deg = kDeg * std::atan2(d.y(), d.x());
    t.elevation_deg = kDeg * std::atan2(d.z(), std::hypot(d.x(), d.y()));
    t.gaze_azimuth_deg = kDeg * std::atan2(g.y(), g.x());
    t.gaze_elevation_deg = kDeg * std::atan2(g.z(), std::hypot(g.x(), g.y()));
    return t;
  }
  return std::nullopt;
}

}  // namespace smart
