#include "controllers/target_filter.h"

#include <cmath>

namespace smart {
namespace {

constexpr double kRad = M_PI / 180.0;
// The fixed point of the base frame the spherical coordinates are taken about: the neck's tilt
// axis over the pan axis (models/smart_head.xml), near the eyes' midpoint at any pose.
const Eigen::Vector3d kOrigin(0, 0, 0.08);
// The velocity's initial uncertainty: a target may already move at up to about this much.
constexpr double kInitialAngularRate = 60 * kRad, kInitialRadialRate = 2.0;

struct Spherical {
  double az, el, range;
};

Spherical toSpherical(const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - kOrigin;
  return {std::atan2(d.y(), d.x()), std::atan2(d.z(), std::hypot(d.x(), d.y())), d.norm()};
}

Eigen::Vector3d fromSpherical(double az, double el, double range) {
  return kOrigin + range * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                           std::sin(el));
}

// The angle a - b wrapped into (-pi, pi].
double wrapped(double a) { return std::remainder(a, 2 * M_PI); }

}  // namespace

void TargetFilter::Axis::predict(double dt, double q) {
  // Constant velocity, white acceleration of spectral density q (Bar-Shalom's discrete model).
  x += v * dt;
  const double p00n = p00 + 2 * dt * p01 + dt * dt * p11 + q * dt * dt * dt / 3;
  const double p01n = p01 + dt * p11 + q * dt * dt / 2;
  const double p11n = p11 + q * dt;
  p00 = p00n;
  p01 = p01n;
  p11 = p11n;
}

void TargetFilter::Axis::update(double z, double r) {
  const double s = p00 + r;
  const double k0 = p00 / s, k1 = p01 / s;
  const double innovation = z - x;
  x += k0 * innovation;
  v += k1 * innovation;
  const double p00n = (1 - k0) * p00, p01n = (1 - k0) * p01, p11n = p11 - k1 * p01;
  p00 = p00n;
  p01 = p01n;
  p11 = p11n;
}

void TargetFilter::restart(const Eigen::Vector3d& p, double t) {
  const Spherical s = toSpherical(p);
  const double dir_var = std::pow(params_.direction_sigma_deg * kRad, 2);
  const double range_var = std::pow(params_.range_sigma_per_m2 * s.range * s.range, 2);
  az_ = {s.az, 0, dir_var, 0, kInitialAngularRate * kInitialAngularRate};
  el_ = {s.el, 0, dir_var, 0, kInitialAngularRate * kInitialAngularRate};
  range_ = {s.range, 0, range_var, 0, kInitialRadialRate * kInitialRadialRate};
  t_ = t;
  started_ = true;
  window_size_ = 0;
  moving_run_ = 0;
  remember({t, az_.x, el_.x, range_.x});
}

void TargetFilter::remember(const Sample& sample) {
  if (window_size_ == kMotionWindow) {
    for (int i = 1; i < kMotionWindow; ++i) window_[i - 1] = window_[i];
    --window_size_;
  }
  window_[window_size_++] = sample;
}

void TargetFilter::fitted(double& az_rate, double& el_rate, double& range_rate,
                          double& sigma_per_noise, int from, int to) const {
  az_rate = el_rate = range_rate = 0;
  sigma_per_noise = INFINITY;
  if (to < 0) to = window_size_;
  if (to - from < 2) return;
  double mean_t = 0;
  for (int i = from; i < to; ++i) mean_t += window_[i].t;
  mean_t /= to - from;
  double stt = 0, sa = 0, se = 0, sr = 0;
  for (int i = from; i < to; ++i) {
    const double dt = window_[i].t - mean_t;
    stt += dt * dt;
    sa += dt * window_[i].az;
    se += dt * window_[i].el;
    sr += dt * window_[i].range;
  }
  if (stt <= 0) return;
  az_rate = sa / stt * std::cos(el_.x);
  el_rate = se / stt;
  range_rate = sr / stt;
  sigma_per_noise = 1 / std::sqrt(stt);
}

void TargetFilter::scatter(double az_rate, double el_rate, double range_rate, double& direction_deg,
                           double& range_m) const {
  direction_deg = range_m = 0;
  const int n = window_size_;
  if (n < 3) return;
  double mean_t = 0, mean[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    mean_t += window_[i].t;
    mean[0] += window_[i].az;
    mean[1] += window_[i].el;
    mean[2] += window_[i].range;
  }
  mean_t /= n;
  for (double& m : mean) m /= n;
  const double c = std::max(1e-6, std::cos(el_.x));
  // fitted() scales the azimuth's rate by cos(el).
  const double rate[3] = {az_rate / c, el_rate, range_rate};
  double ss_dir = 0, ss_range = 0;
  for (int i = 0; i < n; ++i) {
    const double dt = window_[i].t - mean_t;
    const double res[3] = {window_[i].az - mean[0] - rate[0] * dt,
                           window_[i].el - mean[1] - rate[1] * dt,
                           window_[i].range - mean[2] - rate[2] * dt};
    ss_dir += std::pow(res[0] * c, 2) + res[1] * res[1];
    ss_range += res[2] * res[2];
  }
  direction_deg = std::sqrt(ss_dir / (2.0 * (n - 2))) / kRad;
  range_m = std::sqrt(ss_range / (n - 2));
}

void TargetFilter::update(const Eigen::Vector3d& p, double t) {
  if (!started_) return restart(p, t);
  const double dt = std::max(0.0, t - t_);
  const double qa = std::pow(params_.angular_acceleration_deg_s2 * kRad, 2);
  const double qr = std::pow(params_.radial_acceleration_m_s2, 2);
  az_.predict(dt, qa);
  el_.predict(dt, qa);
  range_.predict(dt, qr);
  const Spherical s = toSpherical(p);
  const double dir_var = std::pow(params_.direction_sigma_deg * kRad, 2);
  // The azimuth's measurement, unwrapped next to the prediction.
  az_.update(az_.x + wrapped(s.az - az_.x), dir_var / std::max(1e-6, std::pow(std::cos(s.el), 2)));
  el_.update(s.el, dir_var);
  range_.update(s.range, std::pow(params_.range_sigma_per_m2 * s.range * s.range, 2));
  t_ = t;
  // The raw point, unwrapped next to the last one, for the motion test.
  const double az =
      window_size_ > 0 ? window_[window_size_ - 1].az + wrapped(s.az - window_[window_size_ - 1].az)
                       : s.az;
  remember({t, az, s.el, s.range});
  moving_run_ = movingNow() ? moving_run_ + 1 : 0;
}

void TargetFilter::rebase(const Eigen::Vector3d& p, double t) {
  if (!started_) return restart(p, t);
  // The velocity stands; the positions are the new point's at time t.
  const Spherical s = toSpherical(p);
  az_.x = s.az;
  el_.x = s.el;
  range_.x = s.range;
  t_ = t;
  window_size_ = 0;
  moving_run_ = 0;
  remember({t, az_.x, el_.x, range_.x});
}

Eigen::Vector3d TargetFilter::positionAt(double t) const {
  const double dt = t - t_;
  return fromSpherical(az_.x + az_.v * dt, el_.x + el_.v * dt,
                       std::max(0.05, range_.x + range_.v * dt));
}

Eigen::Vector3d TargetFilter::velocity() const {
  const double h = 1e-3;
  return (positionAt(t_ + h) - positionAt(t_)) / h;
}

double TargetFilter::fittedAngularSpeedDegS() const {
  double a, e, r, k;
  fitted(a, e, r, k);
  return std::hypot(a, e) / kRad;
}

double TargetFilter::fittedRadialSpeedMS() const {
  double a, e, r, k;
  fitted(a, e, r, k);
  return r;
}

bool TargetFilter::halvesAgree(bool radial) const {
  constexpr int kMinForHalves = 6;
  if (window_size_ < kMinForHalves) return true;
  const int mid = window_size_ / 2;
  double a[2], e[2], r[2], k;
  fitted(a[0], e[0], r[0], k, 0, mid);
  fitted(a[1], e[1], r[1], k, mid, window_size_);
  auto alike = [](double s0, double s1, double min_each) {
    return s0 >= min_each && s1 >= min_each && s0 <= 3 * s1 && s1 <= 3 * s0;
  };
  if (radial)
    return r[0] * r[1] > 0 && alike(std::abs(r[0]), std::abs(r[1]), 0.5 * params_.min_radial_m_s);
  const double s0 = std::hypot(a[0], e[0]) / kRad, s1 = std::hypot(a[1], e[1]) / kRad;
  return a[0] * a[1] + e[0] * e[1] > 0 && alike(s0, s1, 0.5 * params_.min_speed_deg_s);
}

bool TargetFilter::still() const {
  if (!started_ || window_size_ < std::min(params_.min_updates, kMotionWindow)) return false;
  double a, e, r, k;
  fitted(a, e, r, k);
  const double speed = std::hypot(a, e) / kRad;
  const double angular_sigma_deg = k * params_.direction_sigma_deg;
  const double range_sigma = k * params_.range_sigma_per_m2 * range_.x * range_.x;
  return speed < std::max(params_.min_speed_deg_s, 2 * angular_sigma_deg) &&
         std::abs(r) < std::max(params_.min_radial_m_s, 2 * range_sigma);
}

bool TargetFilter::movingNow() const {
  if (!started_ || window_size_ < std::min(params_.min_updates, kMotionWindow)) return false;
  double a, e, r, k;
  fitted(a, e, r, k);
  // The slope's deviation for the direction's noise (per axis; the speed is the norm of two),
  // and for the range's at this range.
  // The points' own scatter about the fitted line where it is larger than the assumed noise: a
  // target tracked far off the axes (FixationWatch), or a track that slides, scatters more.
  double scatter_deg, scatter_m;
  scatter(a, e, r, scatter_deg, scatter_m);
  const double angular_sigma_deg = k * std::max(params_.direction_sigma_deg, scatter_deg);
  const double range_sigma =
      k * std::max(params_.range_sigma_per_m2 * range_.x * range_.x, scatter_m);
  const double speed = std::hypot(a, e) / kRad;
  const bool turning = speed > params_.min_speed_deg_s &&
                       speed > params_.moving_sigmas * angular_sigma_deg && halvesAgree(false);
  const bool receding = std::abs(r) > params_.min_radial_m_s &&
                        std::abs(r) > params_.moving_sigmas * range_sigma && halvesAgree(true);
  return turning || receding;
}

}  // namespace smart
