// SimHead: the HeadBackend of the simulated head. MuJoCo physics steps in wait() (faster than
// real time unless realtime is set); grab() renders both eyes through EGL; joint targets are
// quantised to encoder counts and slewed at the model's velocity limits, as the firmware does.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>

#include "camera/camera_model.h"
#include "head/head_backend.h"
#include "head/head_defaults.h"
#include "head/head_kinematics.h"
#include "sim/mujoco_head.h"
#include "sim/simulated_cameras.h"

namespace smart {

struct SimHeadOptions {
  std::filesystem::path scene;
  int width = kDefaultImageWidth, height = kDefaultImageHeight;
  double baseline_m = kDefaultBaselineM;
  bool realtime = false;  // wait() also waits on the wall clock
  // Channels grab() renders; segmentation costs one more pass and is only for ground truth.
  unsigned channels = kRenderColor;
  CameraModelParams camera;  // the eyes' camera model (camera/camera_model.h); ideal by default
};

class SimHead : public HeadBackend {
 public:
  explicit SimHead(const SimHeadOptions& options);
  ~SimHead() override;

  std::string name() const override { return "sim"; }
  HeadState read() override;
  void write(const JointVector& targets) override;
  void grab(StereoFrame& frame) override;
  void wait(double seconds) override;
  void stop() override;
  // Places the joints (and targets) at q at rest at once (setPose).
  void placeAt(const JointVector& q) override { setPose(q); }
  JointLimits limits() const override { return limits_; }
  EncoderCalibration encoder() const override { return encoder_; }
  double baseline() const override { return mujoco_.baseline(); }

  // For the backend factory (ground truth, the free camera's world) and tests: a controller
  // must not use these.
  MujocoHead& mujoco() { return mujoco_; }
  SimulatedCameras& cameras() { return *cameras_; }
  // Places the joints (and targets) at q at rest: the start pose of a run.
  void setPose(const JointVector& q);

 private:
  SimHeadOptions options_;
  MujocoHead mujoco_;
  std::unique_ptr<SimulatedCameras> cameras_;
  JointLimits limits_;
  EncoderCalibration encoder_;
  JointVector goal_;  // last commanded targets (count-quantised); ctrl slews towards it
  std::chrono::steady_clock::time_point wall_start_;
  double sim_start_ = 0;
};

}  // namespace smart
