#include "motor_model.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace smart::bench {

MotorModel::MotorModel(const MotorParams& params, double counts_per_rev, double initial_angle)
    : params_(params),
      counts_per_rad_(counts_per_rev / (2 * M_PI)),
      initial_angle_(initial_angle),
      angle_(initial_angle) {
  require(params.no_load_speed > 0 && params.time_constant > 0,
          "motor: no_load_speed and time_constant must be positive");
  require(counts_per_rev > 0, "motor: counts_per_rev must be positive");
  require(initial_angle >= params.lower_stop && initial_angle <= params.upper_stop,
          "motor: initial angle outside the end stops");
}

// Normalised DC motor: torque/stall = duty - speed/no_load_speed (back EMF) - load, with
// J/stall chosen so that the unloaded speed has the given time constant.
void MotorModel::step(double duty, double dt) {
  duty = std::clamp(duty, -1.0, 1.0);
  const double drive =
      duty - velocity_ / params_.no_load_speed - params_.gravity * std::cos(angle_);
  const double gain = params_.no_load_speed / params_.time_constant;  // rad/s^2 per unit torque
  if (velocity_ == 0 && std::abs(drive) <= params_.friction) {
    // Static friction holds the joint.
  } else {
    const double direction =
        velocity_ != 0 ? (velocity_ > 0 ? 1.0 : -1.0) : (drive > 0 ? 1.0 : -1.0);
    const double next = velocity_ + gain * (drive - params_.friction * direction) * dt;
    // Friction stops the joint rather than reversing it.
    velocity_ = (velocity_ != 0 && next * velocity_ < 0) ? 0 : next;
  }
  angle_ += velocity_ * dt;
  if (angle_ < params_.lower_stop || angle_ > params_.upper_stop) {
    angle_ = std::clamp(angle_, params_.lower_stop, params_.upper_stop);
    velocity_ = 0;
  }
}

int64_t MotorModel::count() const {
  return static_cast<int64_t>(std::floor((angle_ - initial_angle_) * counts_per_rad_));
}

static int phase(int64_t count) { return static_cast<int>(((count % 4) + 4) % 4); }
bool MotorModel::channelA(int64_t count) { return phase(count) == 1 || phase(count) == 2; }
bool MotorModel::channelB(int64_t count) { return phase(count) == 2 || phase(count) == 3; }

}  // namespace smart::bench
