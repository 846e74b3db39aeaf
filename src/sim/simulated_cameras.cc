#include "sim/simulated_cameras.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace smart {
namespace {

// One wide pinhole both eyes render through (one renderer, one size): the larger of the two
// eyes' needs, at the larger focal length, so neither eye's centre is upsampled.
WideRender commonWideRender(const DistortionRemap& left, const DistortionRemap& right) {
  const WideRender& a = left.wide();
  const WideRender& b = right.wide();
  WideRender w;
  const double f = std::max(a.camera.fy, b.camera.fy);
  // Each eye's half-extent in normalised coordinates, at the common focal length.
  const double half_x = std::max(a.camera.cx / a.camera.fx, b.camera.cx / b.camera.fx);
  const double half_y = std::max(a.camera.cy / a.camera.fy, b.camera.cy / b.camera.fy);
  w.camera.width = 2 * static_cast<int>(std::ceil(f * half_x));
  w.camera.height = 2 * static_cast<int>(std::ceil(f * half_y));
  w.camera.fx = w.camera.fy = f;
  w.camera.cx = 0.5 * w.camera.width;
  w.camera.cy = 0.5 * w.camera.height;
  w.fovy_rad = 2 * std::atan(w.camera.cy / f);
  return w;
}

}  // namespace

SimulatedCameras::SimulatedCameras(MujocoHead& head, int width, int height,
                                   const CameraModelParams& params, int multisamples)
    : head_(head), width_(width), height_(height) {
  require(width > 0 && height > 0, "image size must be positive, got " + std::to_string(width) +
                                       "x" + std::to_string(height));
  nominal_ = head.cameraIntrinsics(Eye::Left, width, height);
  if (isIdeal(params)) {
    renderer_ = std::make_unique<StereoRenderer>(head, width, height);
    return;
  }
  truth_ = drawCameraPair(params, nominal_);
  const int max_w = head.model()->vis.global.offwidth, max_h = head.model()->vis.global.offheight;
  for (int e = 0; e < 2; ++e)
    remap_[e] = std::make_unique<DistortionRemap>(truth_->eye[e].lens, max_w, max_h);
  const WideRender wide = commonWideRender(*remap_[0], *remap_[1]);
  for (int e = 0; e < 2; ++e) {
    remap_[e] = std::make_unique<DistortionRemap>(truth_->eye[e].lens, wide);
    sensor_[e] = std::make_unique<SensorModel>(truth_->eye[e].sensor, cv::Size(width, height),
                                               eyeNoiseSeed(truth_->seed, e));
    head.setCameraFovy(static_cast<Eye>(e), wide.fovy_rad);
    head.setCameraMounting(static_cast<Eye>(e), truth_->eye[e].zero_offset_rad,
                           truth_->eye[e].pitch_offset_rad);
  }
  head.setOffscreenSamples(multisamples);
  renderer_ = std::make_unique<StereoRenderer>(head, wide.camera.width, wide.camera.height);
  ring_.resize(truth_->latency_frames + 1);
}

SimulatedCameras::~SimulatedCameras() = default;

void SimulatedCameras::renderEyeThroughLens(Eye eye, EyeImage& out, unsigned channels) {
  const int e = static_cast<int>(eye);
  renderer_->renderEye(eye, wide_, channels);
  if (channels & kRenderColor) {
    remap_[e]->remapColor(wide_.color, out.color);
    if (truth_->exposure_time_s > 0) {
      // The eye's rotation during the exposure sweeps the scene across the image. In the camera
      // frame (x right, y down): the gaze's pan (neck and eye, about the head's up) turns about
      // -y, the neck's tilt (about the head's left, positive down) about -x.
      const JointVector v = head_.jointVelocities();
      const double pan = v[static_cast<int>(HeadJoint::NeckPan)] + v[eyePanJoint(eye)];
      const Eigen::Vector3d omega(-v[static_cast<int>(HeadJoint::NeckTilt)], -pan, 0);
      const Eigen::Vector2d sweep =
          motionBlurSweepPx(truth_->eye[e].lens.pinhole, omega, truth_->exposure_time_s);
      blur_[e].apply(out.color, sweep.x(), sweep.y());
    }
    sensor_[e]->apply(out.color);
  }
  if (channels & kRenderDepth) remap_[e]->remapNearest(wide_.depth, out.depth);
  if (channels & kRenderSegmentation) remap_[e]->remapNearest(wide_.segmentation, out.segmentation);
  out.camera = nominal_;
  out.world_T_camera = wide_.world_T_camera;
}

void SimulatedCameras::renderNow(StereoFrame& frame, unsigned channels) {
  renderEyeThroughLens(Eye::Left, frame.left, channels);
  renderEyeThroughLens(Eye::Right, frame.right, channels);
  frame.time = head_.time();
}

void SimulatedCameras::grab(StereoFrame& frame, unsigned channels) {
  frame.frames_late = 0;
  frame.exposure_s = truth_ ? truth_->exposure_time_s : 0;
  if (!truth_) {
    renderer_->render(frame, channels);
    return;
  }
  if (truth_->latency_frames == 0) {
    renderNow(frame, channels);
    return;
  }
  // The ring holds latency + 1 frames: render into a free slot, deliver the oldest once
  // latency frames are in flight (until then, the first frame: a camera just switched on).
  const int slots = static_cast<int>(ring_.size());
  int slot = 0;
  while (std::find(pending_.begin(), pending_.end(), slot) != pending_.end()) ++slot;
  renderNow(ring_[slot], channels);
  pending_.push_back(slot);
  const int deliver = pending_.front();
  frame.frames_late = static_cast<int>(pending_.size()) - 1;
  if (static_cast<int>(pending_.size()) == slots) pending_.erase(pending_.begin());
  const StereoFrame& src = ring_[deliver];
  for (int e = 0; e < 2; ++e) {
    const EyeImage& s = src.eye(static_cast<Eye>(e));
    EyeImage& d = frame.eye(static_cast<Eye>(e));
    s.color.copyTo(d.color);
    if (channels & kRenderDepth) s.depth.copyTo(d.depth);
    if (channels & kRenderSegmentation) s.segmentation.copyTo(d.segmentation);
    d.camera = s.camera;
    d.world_T_camera = s.world_T_camera;
  }
  frame.time = src.time;
}

void SimulatedCameras::renderSegmentation(Eye eye, EyeImage& out) {
  if (!truth_) {
    renderer_->renderEye(eye, out, kRenderSegmentation);
    return;
  }
  renderer_->renderEye(eye, wide_, kRenderSegmentation);
  remap_[static_cast<int>(eye)]->remapNearest(wide_.segmentation, out.segmentation);
}

Eigen::Vector3d SimulatedCameras::ray(Eye eye, double u, double v) const {
  if (!truth_) return nominal_.ray(u, v);
  return truth_->eye[static_cast<int>(eye)].lens.ray(u, v);
}

}  // namespace smart
