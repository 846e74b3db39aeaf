// StereoRenderer: MuJoCo offscreen rendering of the head's two eye cameras through the current
// OpenGL (EGL) context. Outputs per eye, top row first: colour (CV_8UC3, BGR), metric depth along
// the optical axis (CV_32FC1, metres) and object identity (CV_16UC1, SceneObject::id, 0 = none).
#pragma once

#include <memory>
#include <vector>

#include "head/stereo_frame.h"
#include "sim/mujoco_head.h"

namespace smart {

enum RenderChannel : unsigned {
  kRenderColor = 1u,
  kRenderDepth = 2u,
  kRenderSegmentation = 4u,
  kRenderAll = 7u,
};

class StereoRenderer {
 public:
  // Needs a current OpenGL context (EglContext). Throws SmartError when width x height exceeds
  // the offscreen buffer the model declares (<visual><global offwidth offheight>).
  StereoRenderer(const MujocoHead& head, int width, int height);
  ~StereoRenderer();
  StereoRenderer(const StereoRenderer&) = delete;
  StereoRenderer& operator=(const StereoRenderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // Renders both eyes at the head's current state into frame, reusing its buffers.
  void render(StereoFrame& frame, unsigned channels = kRenderColor | kRenderDepth);
  void renderEye(Eye eye, EyeImage& out, unsigned channels);
  // Metric depth (metres) of an OpenGL depth-buffer value with the model's near/far planes.
  double metricDepth(float buffer_value) const;

 private:
  struct Impl;
  const MujocoHead& head_;
  int width_, height_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace smart
