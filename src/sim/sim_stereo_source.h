// SimStereoSource: the cameras of a serial head rendered by MuJoCo: the scene with the head posed
// at the angles the firmware reports, a whole closed loop through the real firmware and link
// (`--cameras sim --scene FILE`). In: joint angles (rad). Out: colour images, as real cameras.
#pragma once

#include <cmath>
#include <filesystem>
#include <memory>

#include "camera/camera_model.h"
#include "head/stereo_source.h"
#include "sim/mujoco_head.h"
#include "sim/simulated_cameras.h"

namespace smart {

class SimStereoSource final : public StereoSource {
 public:
  // Throws SmartError for a missing or head-less scene, or a size beyond the offscreen buffer.
  SimStereoSource(const std::filesystem::path& scene, int width, int height, double baseline,
                  const CameraModelParams& camera = {});
  ~SimStereoSource() override;
  // The scene's time is head_time_s less the first grab's: its moving bodies start with the run.
  void grab(const JointVector& head_angles, double head_time_s, StereoFrame& frame) override;

  // For the backend factory and tests: the world behind the images (posed at the last grab's
  // angles) and its renderer, for the ground truth and the free camera view.
  const MujocoHead& world() const { return head_; }
  MujocoHead& world() { return head_; }
  SimulatedCameras& cameras() { return *cameras_; }

 private:
  MujocoHead head_;
  std::unique_ptr<SimulatedCameras> cameras_;
  double first_head_time_s_ = NAN;  // the head's clock at the first grab
};

}  // namespace smart
