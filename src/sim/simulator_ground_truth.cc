#include "sim/simulator_ground_truth.h"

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

}  // namespace smart
