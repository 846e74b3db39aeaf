// A DC motor with gearbox and incremental encoder on one joint of the head, as the bench sees it.
// In: signed PWM duty (-1..1) and a time step. Out: output-shaft angle and the quadrature phase.
#pragma once

#include <cstdint>

namespace smart::bench {

struct MotorParams {
  double no_load_speed = 4.0;   // output rad/s at full duty, unloaded
  double time_constant = 0.01;  // s, mechanical: speed reaches 63 % of a step in this time
  double friction = 0.03;       // Coulomb friction as a fraction of stall torque
  double gravity = 0.0;         // load torque at 0 rad as a fraction of stall torque (x cos)
  double lower_stop = -3.2;     // rad, hard end stops of the mechanism
  double upper_stop = 3.2;
};

class MotorModel {
 public:
  // counts_per_rev: encoder counts (x4) per output revolution; initial_angle: where the joint
  // is at power-up (the encoder counts 0 there: it is incremental).
  MotorModel(const MotorParams& params, double counts_per_rev, double initial_angle);

  // Advances by dt seconds at the given duty (clamped to -1..1).
  void step(double duty, double dt);

  double angle() const { return angle_; }        // rad, output shaft
  double velocity() const { return velocity_; }  // rad/s
  // Encoder count: floor of the travel since power-up in counts.
  int64_t count() const;
  // Channel levels for count c: the phase sequence 00, 10, 11, 01 (A leads B going forward).
  static bool channelA(int64_t count);
  static bool channelB(int64_t count);

 private:
  MotorParams params_;
  double counts_per_rad_;
  double initial_angle_;
  double angle_;
  double velocity_ = 0;
};

}  // namespace smart::bench
