// HeadBackend: the one seam between the controller and a head. The MuJoCo simulation and the
// serial link to the Atmega128 firmware implement it; the controller cannot tell which it drives.
// read() the state, write() joint targets, grab() a stereo pair, wait() for time to pass;
// placeAt() a pose between runs. Made by src/backends; the camera source is head/stereo_source.h.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "head/encoder.h"
#include "head/head_joints.h"
#include "head/joint_limits.h"
#include "head/stereo_frame.h"

namespace smart {

struct HeadState {
  JointVector angles = JointVector::Zero();                     // rad, from the encoders
  CountVector counts = CountVector::Zero();                     // raw encoder counts
  JointVector velocities = JointVector::Zero();                 // rad/s
  Eigen::Vector3d tilt_acceleration = Eigen::Vector3d::Zero();  // m/s^2, head frame
  uint32_t fault_flags = 0;  // backend-specific bits, 0 = healthy
  double time = 0;           // seconds on the backend's clock
};

// A time the link to the head did not answer and then came back (a radio dropping for
// seconds): when it ended on the backend's clock, how long it lasted, and what was waiting.
struct LinkOutage {
  double ended_at_s = 0;  // HeadState::time of the first state after it (set by the controller)
  double duration_s = 0;  // wall time from the first unanswered try to the reply
  std::string request;    // "MOVE", "READ_STATE", ...
};

class HeadBackend {
 public:
  virtual ~HeadBackend() = default;

  virtual std::string name() const = 0;  // "sim", "serial"
  virtual HeadState read() = 0;
  // Joint targets in radians; throws SmartError for a target outside limits() (never sent).
  virtual void write(const JointVector& targets) = 0;
  // The stereo pair seen at the current state.
  virtual void grab(StereoFrame& frame) = 0;
  // Lets `seconds` pass on the backend's clock: physics steps in simulation, a wait on hardware.
  virtual void wait(double seconds) = 0;
  // Stops every motor where it is (targets := current angles).
  virtual void stop() = 0;
  // Brings the head to rest at q (a start or rest pose, not a control step): the simulator puts
  // it there at once, hardware drives there and waits. Throws SmartError when it cannot.
  virtual void placeAt(const JointVector& q) = 0;
  virtual JointLimits limits() const = 0;
  virtual EncoderCalibration encoder() const = 0;
  // Distance between the optical centres at zero eye pan, metres.
  virtual double baseline() const = 0;
  // The link outages since the last call (a backend without a link has none).
  virtual std::vector<LinkOutage> takeLinkOutages() { return {}; }
};

}  // namespace smart
