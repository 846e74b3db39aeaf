// StereoFrame: what a head's two cameras saw at one moment, as every backend delivers it.
// Per eye, top row first: colour (CV_8UC3, BGR), and from the simulator metric depth along the
// optical axis (CV_32FC1, metres) and object identity (CV_16UC1, 0 = none) for ground truth.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "core/pinhole_camera.h"
#include "head/head_joints.h"

namespace smart {

struct EyeImage {
  cv::Mat color;         // CV_8UC3, BGR
  cv::Mat depth;         // CV_32FC1, metres along the optical axis (empty from real cameras)
  cv::Mat segmentation;  // CV_16UC1, object id (MuJoCo root body id), 0 = world/sky/head
  PinholeCamera camera;
  // Camera frame (x right, y down, z forward) to world; identity where unknown (real head).
  Eigen::Isometry3d world_T_camera = Eigen::Isometry3d::Identity();
};

struct StereoFrame {
  EyeImage left, right;
  double time = 0;  // seconds on the backend's clock
  // The images were exposed this many grabs before this one (the cameras' latency in frames):
  // the controller pairs them with the joint angles read then.
  int frames_late = 0;
  // How long each image was exposed (s), as the cameras report it; 0: unknown or instantaneous.
  // An eye turning at w rad/s smears its image over about w * exposure_s * fx pixels.
  double exposure_s = 0;
  EyeImage& eye(Eye e) { return e == Eye::Left ? left : right; }
  const EyeImage& eye(Eye e) const { return e == Eye::Left ? left : right; }
};

}  // namespace smart
