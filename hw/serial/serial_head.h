// SerialHead: the real SMART-v1.0 head (ATmega128 firmware over the ZigBee serial link) as a
// HeadBackend. In: joint targets (rad), checked against the firmware's limits before sending.
// Out: encoder angles, velocities, tilt sensor and faults; stereo pairs from a StereoSource.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "head/head_backend.h"
#include "head/head_defaults.h"
#include "head/stereo_source.h"
#include "serial_link.h"
#include "video_stereo_source.h"

namespace smart {

struct SerialHeadOptions {
  SerialLinkOptions link;
  VideoCameraOptions cameras;  // makeSerialHead's cameras; devices "" or "none": no cameras
  double baseline = kDefaultBaselineM;  // m, measured on the head
  bool calibrate_from_tilt = true;  // set neck_tilt's encoder offset from the tilt sensor at start
  // A frame's read() takes the state that came back with the previous frame's command when no
  // longer ago than this (no READ_STATE round trip); else it asks for the state.
  std::chrono::milliseconds reuse_state_within{5};
  // placeAt(): done when every joint is this close to its target (rad) and slower than
  // place_speed (rad/s); a SmartError after place_timeout.
  double place_tolerance = 1e-3, place_speed = 1e-2;
  std::chrono::milliseconds place_timeout{3000};
};

class SerialHead final : public HeadBackend {
 public:
  // Pings the firmware and checks protocol version and encoder scale; then (optionally)
  // calibrates neck_tilt from the tilt sensor, the paper's "offset before moving".
  SerialHead(const SerialHeadOptions& options, std::unique_ptr<StereoSource> cameras);
  ~SerialHead() override;

  std::string name() const override { return "serial"; }
  HeadState read() override;
  void write(const JointVector& targets) override;
  void grab(StereoFrame& frame) override;
  void wait(double seconds) override;
  void stop() override;
  // Sends q and waits (keeping the link alive) until every joint is within place_tolerance of it
  // and still; throws SmartError naming the farthest joint after place_timeout.
  void placeAt(const JointVector& q) override;
  JointLimits limits() const override { return limits_; }
  EncoderCalibration encoder() const override { return encoder_; }
  double baseline() const override { return options_.baseline; }
  // The link's outages (SerialLink::takeOutages); the controller stamps ended_at_s with the
  // state it reads next.
  std::vector<LinkOutage> takeLinkOutages() override;

  SerialLink& link() { return link_; }
  const smart_pong& firmware() const { return pong_; }

 private:
  SerialHeadOptions options_;
  SerialLink link_;
  std::unique_ptr<StereoSource> cameras_;
  smart_pong pong_{};
  EncoderCalibration encoder_;
  JointLimits limits_;
  CountVector lower_counts_, upper_counts_;
  // The state is read when the previous frame's command went out (MOVE's reply), or afresh.
  HeadState stateOf(uint32_t uptime_ms, const int32_t (&position)[SMART_JOINTS],
                    const int32_t (&velocity)[SMART_JOINTS], uint16_t fault_flags,
                    uint16_t tilt_adc);

  JointVector last_angles_ = JointVector::Zero();
  double last_time_s_ = 0;  // the head's clock at the last read (the firmware's uptime)
  std::chrono::steady_clock::time_point next_tick_{};  // wait(): the end of the current period
  // MOVE's state, and when it arrived: read() uses it when it came less than
  // SerialHeadOptions::reuse_state_within ago (the loop went straight on to its next frame).
  std::optional<HeadState> moved_state_;
  std::chrono::steady_clock::time_point moved_at_{};
};

// Joint limits as the firmware enforces them (generated from models/smart_head.xml) and its
// speed caps, in radians.
JointLimits firmwareJointLimits();

// neck_tilt angle (rad) a still head reads from the tilt sensor's 10-bit ADC value.
double tiltAngleFromAdc(uint16_t adc);

// A serial head with real cameras (or none): opens the link and options.cameras' video devices.
// Cameras rendered by the simulator are given to the constructor instead (src/backends).
std::unique_ptr<SerialHead> makeSerialHead(const SerialHeadOptions& options);

}  // namespace smart
