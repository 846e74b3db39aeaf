#include "sim/sim_stereo_source.h"

#include "sim/egl_context.h"

namespace smart {

SimStereoSource::SimStereoSource(const std::filesystem::path& scene, int width, int height,
                                 double baseline, const CameraModelParams& camera)
    : head_(scene) {
  sharedEglContext().makeCurrent();  // the process's one context, as SimHead uses
  head_.setBaseline(baseline);
  cameras_ = std::make_unique<SimulatedCameras>(head_, width, height, camera);
}

SimStereoSource::~SimStereoSource() = default;

void SimStereoSource::grab(const JointVector& head_angles, double head_time_s, StereoFrame& frame) {
  if (std::isnan(first_head_time_s_) || head_time_s < first_head_time_s_)
    first_head_time_s_ = head_time_s;  // the first grab, or a firmware that restarted
  head_.setSceneTime(head_time_s - first_head_time_s_);
  head_.setPose(head_.lowerLimits().cwiseMax(head_angles).cwiseMin(head_.upperLimits()));
  // Colour only, as real cameras give; the ground truth casts rays in world() instead.
  cameras_->grab(frame, kRenderColor);
}

}  // namespace smart
