#include "sim/sim_head.h"

#include <thread>

#include "core/error.h"
#include "sim/egl_context.h"

namespace smart {

SimHead::SimHead(const SimHeadOptions& options) : options_(options), mujoco_(options.scene) {
  mujoco_.setBaseline(options.baseline_m);
  sharedEglContext();
  cameras_ =
      std::make_unique<SimulatedCameras>(mujoco_, options.width, options.height, options.camera);
  limits_ = mujoco_.limits();
  encoder_.counts_per_revolution = mujoco_.encoderCountsPerRevolution();
  goal_ = mujoco_.jointTargets();
  wall_start_ = std::chrono::steady_clock::now();
  sim_start_ = mujoco_.time();
}

SimHead::~SimHead() = default;

HeadState SimHead::read() {
  HeadState s;
  // The controller sees what encoders would report: angles quantised to counts.
  s.counts = encoder_.toCounts(mujoco_.jointAngles());
  s.angles = encoder_.toRadians(s.counts);
  s.velocities = mujoco_.jointVelocities();
  s.tilt_acceleration = mujoco_.tiltAcceleration();
  s.time = mujoco_.time();
  return s;
}

void SimHead::write(const JointVector& targets) {
  limits_.requireWithin(targets);
  // Targets travel as encoder counts, as on the real head; clamp the rounding back into range.
  goal_ = limits_.clamp(encoder_.toRadians(encoder_.toCounts(targets)));
}

void SimHead::grab(StereoFrame& frame) { cameras_->grab(frame, options_.channels); }

void SimHead::wait(double seconds) {
  const double dt = mujoco_.timestep();
  const int steps = std::max(1, static_cast<int>(std::lround(seconds / dt)));
  const JointVector max_step = limits_.velocity * dt;
  mujoco_.step(steps, [&](int) {
    // Velocity-limited trajectory to the goal, as the firmware's PID set-point generator.
    JointVector ctrl = mujoco_.jointTargets();
    ctrl += (goal_ - ctrl).cwiseMax(-max_step).cwiseMin(max_step);
    mujoco_.setJointTargets(limits_.clamp(ctrl));
  });
  if (options_.realtime) {
    const auto due = wall_start_ + std::chrono::duration<double>(mujoco_.time() - sim_start_);
    std::this_thread::sleep_until(due);
  }
}

void SimHead::stop() {
  goal_ = limits_.clamp(mujoco_.jointAngles());
  mujoco_.setJointTargets(goal_);
}

void SimHead::setPose(const JointVector& q) {
  mujoco_.setPose(q);
  goal_ = q;
  cameras_->flush();  // a pose placed at once: no frame of the old pose is still in flight
}

}  // namespace smart
