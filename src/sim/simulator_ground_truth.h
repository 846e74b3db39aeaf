// SimulatorGroundTruth: the GroundTruth of a simulated scene, for the simulated head and for a
// serial head whose cameras are rendered: rays cast in a MujocoHead posed at the frame's joint
// angles, visibility from a segmentation render. In: the posed world. Out: objects, errors.
#pragma once

#include "head/ground_truth.h"
#include "head/stereo_frame.h"
#include "sim/mujoco_head.h"
#include "sim/simulated_cameras.h"

namespace smart {

class SimulatorGroundTruth final : public GroundTruth {
 public:
  // world and cameras (which render world as the images show it) are not owned and must outlive
  // this; whoever poses world at the frame's angles (SimHead, SimStereoSource) keeps it current.
  SimulatorGroundTruth(const MujocoHead& world, SimulatedCameras& cameras);

  FixationTruth fixation() const override;
  std::string objectOnAxis(Eye eye) const override;
  std::string objectAt(Eye eye, double x, double y) const override;
  bool objectInView(Eye eye, const std::string& object) override;
  std::optional<ObjectTruth> objectTruth(const std::string& object) const override;

 private:
  const MujocoHead& world_;
  SimulatedCameras& cameras_;
  EyeImage scratch_;  // the visibility render's buffers, reused: no allocation after the first
};

}  // namespace smart
