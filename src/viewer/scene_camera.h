// SceneCamera: the scene seen from a free camera that a person orbits and zooms (MuJoCo's
// mjCAMERA_FREE and mjv_moveCamera), rendered offscreen through the current (EGL) context, with
// the eyes' lines of sight, the depth estimate and the fixated places drawn into the scene.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/mujoco_head.h"

namespace smart {

// What the head is doing, in world coordinates, for the scene view.
struct GazeMarks {
  bool have_estimate = false;
  Eigen::Vector3d eyes[2];               // optical centres
  Eigen::Vector3d estimate;              // the landmark's triangulated point (the depth estimate)
  std::vector<Eigen::Vector3d> fixated;  // every fixation since the start or the last reset
};

class SceneCamera {
 public:
  // Needs a current OpenGL context (EglContext). A view larger than the model's offscreen buffer
  // is rendered at the largest size that fits and scaled up. The camera starts behind and above
  // the head.
  SceneCamera(const MujocoHead& head, int width, int height);
  ~SceneCamera();
  SceneCamera(const SceneCamera&) = delete;
  SceneCamera& operator=(const SceneCamera&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // Mouse motion as a fraction of the view's height: orbit (drag), pan (right drag), zoom (wheel).
  void orbit(double dx, double dy);
  void pan(double dx, double dy);
  void zoom(double amount);
  void resetView();

  // Renders the head's current state (CV_8UC3 BGR, top row first), buffers reused.
  void render(const GazeMarks& marks, cv::Mat& out);

 private:
  struct Impl;
  const MujocoHead& head_;
  int width_, height_;
  int render_width_, render_height_;  // within the offscreen buffer
  std::unique_ptr<Impl> impl_;
};

}  // namespace smart
