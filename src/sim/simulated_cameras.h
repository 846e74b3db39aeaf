// SimulatedCameras: the head's two cameras as real ones are (camera/camera_model.h): the scene
// rendered through a wider ideal pinhole and remapped through each eye's lens, blurred by the
// eye's rotation during the exposure, with vignetting, exposure, white balance and sensor noise,
// delivered latency frames late, each camera mounted with its offsets. The ideal camera renders
// as before, untouched. In: the posed MujocoHead. Out: StereoFrames as the cameras deliver them.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "camera/camera_model.h"
#include "camera/distortion_remap.h"
#include "camera/motion_blur.h"
#include "camera/sensor_model.h"
#include "head/stereo_frame.h"
#include "sim/mujoco_head.h"
#include "sim/stereo_renderer.h"

namespace smart {

class SimulatedCameras {
 public:
  // Draws the pair from params around the model's camera at width x height, sets the mounting
  // errors and the wide render's field of view on head's model, and makes the renderer (needs
  // a current GL context). Throws SmartError for a lens that folds or a wide render above the
  // scene's offscreen buffer.
  // multisamples: offscreen multisampling of the wide render (a lens and a sensor integrate over
  // each pixel, a single sample aliases edges); llvmpipe's resolve costs about 12 ms a frame, so
  // the loop renders with none and calibration views, still and untimed, with 4.
  SimulatedCameras(MujocoHead& head, int width, int height, const CameraModelParams& params,
                   int multisamples = 0);
  ~SimulatedCameras();

  int width() const { return width_; }
  int height() const { return height_; }
  bool ideal() const { return !truth_; }
  // The true parameters of the pair; null for the ideal camera.
  const CameraPairTruth* truth() const { return truth_ ? &*truth_ : nullptr; }
  // The camera each delivered image claims: the model's ideal pinhole at width x height, what a
  // controller without calibration assumes.
  const PinholeCamera& nominal() const { return nominal_; }

  // The frame the cameras deliver now: rendered at the head's current state and returned
  // latency frames later (each call is one frame). frame.time and world_T_camera are those of
  // the exposure. Depth and segmentation, when asked, are remapped through the lens (nearest).
  void grab(StereoFrame& frame, unsigned channels);
  // Forgets the frames in flight (a new pose placed at once: a new run).
  void flush() { pending_.clear(); }
  // One eye's segmentation at the current state, as the delivered image's pixels show it.
  void renderSegmentation(Eye eye, EyeImage& out);
  // The world ray (camera frame, z = 1) through a pixel of a delivered image (continuous
  // coordinates): through the true lens, or the ideal pinhole.
  Eigen::Vector3d ray(Eye eye, double u, double v) const;

 private:
  void renderNow(StereoFrame& frame, unsigned channels);
  void renderEyeThroughLens(Eye eye, EyeImage& out, unsigned channels);

  MujocoHead& head_;
  int width_, height_;
  PinholeCamera nominal_;
  std::optional<CameraPairTruth> truth_;
  std::unique_ptr<StereoRenderer> renderer_;  // at the wide size with a camera model
  std::array<std::unique_ptr<DistortionRemap>, 2> remap_;
  std::array<std::unique_ptr<SensorModel>, 2> sensor_;
  std::array<MotionBlur, 2> blur_;
  EyeImage wide_;  // the wide render, reused
  // Frames in flight, oldest first; a ring of latency + 1 frames reused without allocation.
  std::vector<StereoFrame> ring_;
  std::vector<int> pending_;  // ring indices, oldest first
};

}  // namespace smart
