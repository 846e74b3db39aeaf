#include "serial_head.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "control_gains.h"
#include "core/error.h"
#include "smart_board.h"
#include "smart_head_constants.h"

namespace smart {
namespace {

constexpr double kGravity = 9.81;
constexpr long kLowerCounts[4] = SMART_HEAD_LOWER_LIMIT_COUNTS;
constexpr long kUpperCounts[4] = SMART_HEAD_UPPER_LIMIT_COUNTS;
constexpr long kModelSpeed[4] = SMART_HEAD_VELOCITY_LIMIT_COUNTS_PER_S;
constexpr long kDecoderSpeed[4] = SMART_FW_DECODER_MAX_COUNTS_PER_S;
// Longest silence on the link while waiting: well inside the firmware's 250 ms watchdog.
constexpr double kKeepAliveSeconds = 0.1;

double millivoltsOf(uint16_t adc) {
  return adc * static_cast<double>(SMART_BOARD_ADC_REF_MV) / 1024.0;
}

EncoderCalibration firmwareEncoder() {
  EncoderCalibration e;
  e.counts_per_revolution = static_cast<double>(SMART_HEAD_COUNTS_PER_REV);
  return e;
}

}  // namespace

JointLimits firmwareJointLimits() {
  const EncoderCalibration e = firmwareEncoder();
  JointLimits l;
  for (int j = 0; j < kHeadJointCount; ++j) {
    const auto joint = static_cast<HeadJoint>(j);
    l.lower[j] = e.toRadians(joint, static_cast<int32_t>(kLowerCounts[j]));
    l.upper[j] = e.toRadians(joint, static_cast<int32_t>(kUpperCounts[j]));
    l.velocity[j] = std::min(kModelSpeed[j], kDecoderSpeed[j]) * 2 * M_PI / e.counts_per_revolution;
  }
  return l;
}

// The sensor reads -g sin(theta) along the head's forward axis (smart_board.h).
double tiltAngleFromAdc(uint16_t adc) {
  const double g = (SMART_BOARD_TILT_ZERO_MV - millivoltsOf(adc)) / SMART_BOARD_TILT_MV_PER_G;
  return std::asin(std::clamp(g, -1.0, 1.0));
}

SerialHead::SerialHead(const SerialHeadOptions& options, std::unique_ptr<StereoSource> cameras)
    : options_(options),
      link_(options.link),
      cameras_(std::move(cameras)),
      encoder_(firmwareEncoder()),
      limits_(firmwareJointLimits()) {
  for (int j = 0; j < kHeadJointCount; ++j) {
    lower_counts_[j] = static_cast<int32_t>(kLowerCounts[j]);
    upper_counts_[j] = static_cast<int32_t>(kUpperCounts[j]);
  }
  pong_ = link_.ping();
  require(pong_.protocol_version == SMART_PROTOCOL_VERSION,
          "serial: firmware on " + link_.port() + " speaks protocol " +
              std::to_string(pong_.protocol_version) + ", expected " +
              std::to_string(SMART_PROTOCOL_VERSION));
  require(pong_.counts_per_rev == static_cast<uint32_t>(SMART_HEAD_COUNTS_PER_REV),
          "serial: firmware on " + link_.port() + " counts " +
              std::to_string(pong_.counts_per_rev) +
              " per revolution, models/smart_head.xml says " +
              std::to_string(SMART_HEAD_COUNTS_PER_REV));
  if (options.calibrate_from_tilt) {
    // The encoders are incremental: at power-up only the tilt sensor knows where neck_tilt is.
    const smart_state s = link_.readState();
    CountVector now;
    for (int j = 0; j < kHeadJointCount; ++j) now[j] = s.position[j];
    now[1] = encoder_.toCounts(HeadJoint::NeckTilt, tiltAngleFromAdc(s.tilt_adc));
    const smart_ack ack = link_.calibrate(now);
    require(ack.status == SMART_STATUS_OK,
            "serial: the firmware refused the tilt calibration (neck_tilt at " +
                std::to_string(tiltAngleFromAdc(s.tilt_adc)) + " rad is beyond its limits)");
  }
}

SerialHead::~SerialHead() {
  try {
    // Leave the motors off, not chasing the last target; a lost link is not waited for again
    // (the run that ends may be ending because of it).
    link_.setGiveUp(std::chrono::milliseconds(0));
    link_.stop();
  } catch (const SmartError&) {
    // The link is gone; the firmware's watchdog stops the motors within 250 ms.
  }
}

HeadState SerialHead::stateOf(uint32_t uptime_ms, const int32_t (&position)[SMART_JOINTS],
                              const int32_t (&velocity)[SMART_JOINTS], uint16_t fault_flags,
                              uint16_t tilt_adc) {
  HeadState h;
  for (int j = 0; j < kHeadJointCount; ++j) {
    h.counts[j] = position[j];
    h.velocities[j] = velocity[j] * 2 * M_PI / encoder_.counts_per_revolution;
  }
  h.angles = encoder_.toRadians(h.counts);
  // One measured axis (forward); the vertical one follows for a still head, sideways is 0.
  const double forward =
      (millivoltsOf(tilt_adc) - SMART_BOARD_TILT_ZERO_MV) / SMART_BOARD_TILT_MV_PER_G * kGravity;
  h.tilt_acceleration = Eigen::Vector3d(
      forward, 0, std::sqrt(std::max(0.0, kGravity * kGravity - forward * forward)));
  h.fault_flags = fault_flags;
  h.time = uptime_ms / 1000.0;
  return h;
}

HeadState SerialHead::read() {
  HeadState h;
  if (moved_state_ && std::chrono::steady_clock::now() - moved_at_ <= options_.reuse_state_within) {
    h = *moved_state_;
  } else {
    const smart_state s = link_.readState();
    h = stateOf(s.uptime_ms, s.position, s.velocity, s.fault_flags, s.tilt_adc);
  }
  moved_state_.reset();
  last_angles_ = h.angles;
  last_time_s_ = h.time;
  return h;
}

std::vector<LinkOutage> SerialHead::takeLinkOutages() {
  std::vector<LinkOutage> out;
  for (const SerialOutage& o : link_.takeOutages())
    out.push_back(
        {0, std::chrono::duration<double>(o.ended - o.began).count(), messageName(o.request_type)});
  return out;
}

void SerialHead::write(const JointVector& targets) {
  const CountVector counts = encoder_.toCounts(targets);
  for (int j = 0; j < kHeadJointCount; ++j) {
    // Checked in counts, as the firmware checks: a command beyond a limit is never sent.
    if (!std::isfinite(targets[j]) || counts[j] < lower_counts_[j] || counts[j] > upper_counts_[j])
      throw SmartError("serial: target " + std::to_string(targets[j]) + " rad for " +
                       std::string(kHeadJointNames[j]) + " is outside its limits [" +
                       std::to_string(limits_.lower[j]) + ", " + std::to_string(limits_.upper[j]) +
                       "] rad; not sent");
  }
  const smart_motion m = link_.move(counts);
  require(m.status == SMART_STATUS_OK, "serial: the firmware refused the targets (status " +
                                           std::to_string(m.status) + ", joint mask 0x" +
                                           std::to_string(m.rejected_mask) + ")");
  moved_state_ = stateOf(m.uptime_ms, m.position, m.velocity, m.fault_flags, m.tilt_adc);
  moved_at_ = std::chrono::steady_clock::now();
}

void SerialHead::grab(StereoFrame& frame) {
  require(cameras_ != nullptr, "serial: this head has no cameras");
  cameras_->grab(last_angles_, last_time_s_, frame);
}

// Waits for the end of the control period: `seconds` after the end of the previous one, so the
// time spent grabbing and computing is part of the period (a loop that overran starts its next
// period now). Waits in wall time but keeps the link alive, so the firmware's watchdog does not
// stop the motors during a long wait.
void SerialHead::wait(double seconds) {
  const auto now = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(seconds));
  next_tick_ = next_tick_ == std::chrono::steady_clock::time_point{}
                   ? now + period
                   : std::max(now, next_tick_ + period);
  const auto end = next_tick_;
  while (true) {
    const auto left = std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count();
    if (left <= 0) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(left, kKeepAliveSeconds)));
    if (left > kKeepAliveSeconds) read();
  }
}

void SerialHead::stop() {
  const smart_ack ack = link_.stop();
  require(ack.status == SMART_STATUS_OK, "serial: the firmware refused STOP");
}

// Polls every 10 ms (wait() keeps the period and the link alive), as the evaluation's move to
// the rest pose did before it was part of the seam.
void SerialHead::placeAt(const JointVector& q) {
  write(q);
  const auto deadline = std::chrono::steady_clock::now() + options_.place_timeout;
  while (true) {
    const HeadState s = read();
    const JointVector off = (s.angles - q).cwiseAbs();
    if (off.maxCoeff() < options_.place_tolerance &&
        s.velocities.cwiseAbs().maxCoeff() < options_.place_speed)
      return;
    if (std::chrono::steady_clock::now() >= deadline) {
      int j = 0;
      off.maxCoeff(&j);
      throw SmartError("serial: the head did not come to rest at its target within " +
                       std::to_string(options_.place_timeout.count()) + " ms (" +
                       std::string(kHeadJointNames[j]) + " at " + std::to_string(s.angles[j]) +
                       " rad, target " + std::to_string(q[j]) + " rad)");
    }
    wait(0.01);
  }
}

std::unique_ptr<SerialHead> makeSerialHead(const SerialHeadOptions& options) {
  std::unique_ptr<StereoSource> cameras;
  if (!options.cameras.devices.empty() && options.cameras.devices != "none")
    cameras = makeVideoStereoSource(options.cameras);
  return std::make_unique<SerialHead>(options, std::move(cameras));
}

}  // namespace smart
