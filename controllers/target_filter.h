// TargetFilter: the state of a tracked target (position and velocity in the head-base frame) from
// its triangulated points, a Kalman filter with a constant-velocity model per spherical coordinate
// (azimuth, elevation, range about a point fixed to the base). In: points and their times. Out:
// the target's position at any time, its speed, and whether it moves.
#pragma once

#include <Eigen/Core>
#include <array>

namespace smart {

struct TargetFilterParams {
  // Process noise: the target's acceleration, white, its spectral density's square root:
  // angular (deg/s^2 per sqrt(Hz)) and radial (m/s^2 per sqrt(Hz)).
  double angular_acceleration_deg_s2 = 100;
  double radial_acceleration_m_s2 = 3;
  // Measurement noise of a triangulated point: its direction (deg) and its range relative to the
  // range squared (m per m^2: a disparity error grows the range error as z^2).
  double direction_sigma_deg = 0.05;
  double range_sigma_per_m2 = 0.007;
  // The target moves when the slope of a straight line fitted to its last points (at most
  // kMotionWindow, at least min_updates since the last restart or rebase) exceeds
  // min_speed_deg_s across the view or min_radial_m_s in depth, each by moving_sigmas of the
  // slope's standard deviation for the measurement noise above. The Kalman velocity, which must
  // follow accelerations, is too noisy to tell a slow target from a still one. From 6 points
  // on, both halves of the window must show the motion too (halvesAgree).
  double min_speed_deg_s = 3.0;
  double min_radial_m_s = 0.15;
  double moving_sigmas = 4.0;
  int min_updates = 4;
  // ...on this many points in a row: a track that slides while the eyes converge on a still
  // landmark looks like motion for a frame or two (table_top's bottle and book did).
  int confirm_updates = 3;
};

class TargetFilter {
 public:
  explicit TargetFilter(const TargetFilterParams& params = {}) : params_(params) {}

  // Starts at point p (head-base frame, m) at time t, velocity unknown (zero, wide).
  void restart(const Eigen::Vector3d& p, double t);
  // A measured point at time t (not earlier than the last).
  void update(const Eigen::Vector3d& p, double t);
  // The tracked point moved to another spot of the same target (the aim moved): position
  // taken from p at time t, the velocity kept.
  void rebase(const Eigen::Vector3d& p, double t);

  // The motion test starts again from the next point (points taken while the eyes saccade are
  // smeared and their track unsure: the test is not made on them).
  void restartMotionTest() {
    window_size_ = 0;
    moving_run_ = 0;
  }

  // The target's position at time t, extrapolated along its velocity.
  Eigen::Vector3d positionAt(double t) const;
  Eigen::Vector3d velocity() const;
  bool moving() const { return moving_run_ >= params_.confirm_updates; }
  // The motion test on the window as it is now (moving() asks it on confirm_updates in a row).
  bool movingNow() const;
  // Whether the fitted motion is consistent with a still target: both speeds below their minimum
  // or within two standard deviations of zero. Not the opposite of moving(): a far target that
  // recedes at 0.5 m/s is neither surely moving nor still.
  bool still() const;
  // The fitted line's speeds (the `moving` test's).
  double fittedAngularSpeedDegS() const;
  double fittedRadialSpeedMS() const;
  static constexpr int kMotionWindow = 12;

 private:
  // One coordinate's constant-velocity filter: x = (value, rate), covariance P.
  struct Axis {
    double x = 0, v = 0;
    double p00 = 0, p01 = 0, p11 = 0;
    void predict(double dt, double q);
    void update(double z, double r);
  };
  Axis az_, el_, range_;  // radians, radians, metres
  // The last measured points (spherical, the azimuth unwrapped), oldest first, for `moving`.
  struct Sample {
    double t, az, el, range;
  };
  std::array<Sample, kMotionWindow> window_{};
  int window_size_ = 0;
  int moving_run_ = 0;  // updates in a row on which movingNow() held
  void remember(const Sample& sample);
  // The least-squares slopes over the window: azimuth (scaled by cos el), elevation, range; and
  // the slope's standard deviation per unit of measurement noise.
  void fitted(double& az_rate, double& el_rate, double& range_rate, double& sigma_per_noise,
              int from = 0, int to = -1) const;
  // The scatter of the window's points about that line (its rates from fitted()): the standard
  // deviation of a direction (deg, both axes pooled) and of the range (m); zero with fewer than
  // three points.
  void scatter(double az_rate, double el_rate, double range_rate, double& direction_deg,
               double& range_m) const;
  // Whether the two halves of the window move alike (same direction, speeds within a factor of
  // three, each at least half the minimum): a track that jumps once (sliding onto another
  // object, a blob that leaks) makes one half steep and the other flat.
  bool halvesAgree(bool radial) const;
  TargetFilterParams params_;
  double t_ = 0;
  bool started_ = false;
};

}  // namespace smart
