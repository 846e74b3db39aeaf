#include "sim/simulator_ground_truth.h"

#include <opencv2/core.hpp>

#include "sim/ground_truth.h"

namespace smart {

SimulatorGroundTruth::SimulatorGroundTruth(const MujocoHead& world, StereoRenderer& renderer)
    : world_(world), renderer_(renderer) {}

FixationTruth SimulatorGroundTruth::fixation() const { return fixationTruth(world_); }

std::string SimulatorGroundTruth::objectOnAxis(Eye eye) const {
  const AxisHit hit = castOpticalAxis(world_, eye);
  return hit.object ? hit.object->name : std::string();
}

std::string SimulatorGroundTruth::objectAt(Eye eye, double x, double y) const {
  const AxisHit hit = castPixelRay(world_, eye, renderer_.width(), renderer_.height(), x, y);
  return hit.object ? hit.object->name : std::string();
}

bool SimulatorGroundTruth::objectInView(Eye eye, const std::string& object) {
  if (object.empty()) return false;
  for (const SceneObject& o : world_.objects()) {
    if (o.name != object) continue;
    renderer_.renderEye(eye, scratch_, kRenderSegmentation);
    return cv::countNonZero(scratch_.segmentation == o.id) > 0;
  }
  return false;
}

}  // namespace smart
