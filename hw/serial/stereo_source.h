// StereoSource: where a hardware head's stereo pair comes from, given to SerialHead from outside.
// In: the head's joint angles (rad) as the encoders report them. Out: a StereoFrame.
// Two implementations: two OpenCV video devices (the real cameras), or the MuJoCo render of a
// scene with the head posed at the reported angles (`--cameras sim --scene FILE`).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "head/head_joints.h"
#include "head/stereo_frame.h"
#include "sim/mujoco_head.h"
#include "sim/stereo_renderer.h"

namespace smart {

class StereoSource {
 public:
  virtual ~StereoSource() = default;
  virtual void grab(const JointVector& head_angles, StereoFrame& frame) = 0;
  // The simulated world behind the cameras, posed at the last grab's angles: its geometry and
  // ground truth. Null for real cameras.
  virtual const MujocoHead* world() const { return nullptr; }
};

// The MuJoCo scene rendered with the head posed at the angles the firmware reports: a whole
// closed loop through the real firmware and link (`--cameras sim --scene FILE`).
class SimStereoSource final : public StereoSource {
 public:
  SimStereoSource(const std::filesystem::path& scene, int width, int height, double baseline);
  ~SimStereoSource() override;
  void grab(const JointVector& head_angles, StereoFrame& frame) override;
  const MujocoHead* world() const override { return &head_; }
  StereoRenderer& renderer() { return *renderer_; }

 private:
  MujocoHead head_;
  std::unique_ptr<StereoRenderer> renderer_;
};

struct StereoSourceOptions {
  std::string cameras = "sim";  // "sim" or "LEFT,RIGHT" video device indices or paths
  std::filesystem::path scene;  // MJCF scene for "sim"
  int width = 320, height = 240;
  double baseline = 0.12;  // m, for "sim"
};

// Throws SmartError naming the device that does not open or the missing scene.
std::unique_ptr<StereoSource> makeStereoSource(const StereoSourceOptions& options);

}  // namespace smart
