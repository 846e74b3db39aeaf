// StereoSource: where a hardware head's stereo pair comes from, given to the serial backend from
// outside. In: the head's joint angles (rad) and clock (s) as it reports them. Out: a StereoFrame.
// Implementations: two OpenCV video devices (hw/serial), the MuJoCo render of a scene with the
// head posed at the reported angles (SimStereoSource, src/sim: `--cameras sim --scene FILE`).
#pragma once

#include "head/head_joints.h"
#include "head/stereo_frame.h"

namespace smart {

class StereoSource {
 public:
  virtual ~StereoSource() = default;
  // head_time_s: the head's clock at the angles (the firmware's uptime); a rendered scene's
  // moving bodies are where they are at that time since the first grab. Cameras ignore it.
  virtual void grab(const JointVector& head_angles, double head_time_s, StereoFrame& frame) = 0;
};

}  // namespace smart
