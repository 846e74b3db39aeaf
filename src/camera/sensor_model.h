// SensorModel: what an inexpensive image sensor adds to the light the lens delivers: exposure and
// white balance gains, vignetting, read and shot noise, 8-bit rounding; BGR 8-bit in, same out.
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace smart {

struct SensorParams {
  double read_noise_sigma = 0;  // grey levels (8-bit), Gaussian
  double shot_noise_gain = 0;   // photon noise: variance += gain * signal (grey levels)
  double vignetting =
      0;  // relative fall-off at the image corner, cos^4-like radial profile, [0, 1)
  double exposure_gain = 1;  // multiplies the signal (exposure difference between eyes)
  std::array<double, 3> white_balance_bgr{1, 1, 1};
};

// Negative or non-finite noise, vignetting outside [0, 1), a gain <= 0 -> SmartError naming
// what + "." + the field.
void validate(const SensorParams& p, const std::string& what);

class SensorModel {
 public:
  SensorModel(const SensorParams& p, cv::Size size, uint64_t seed);

  // In place, CV_8UC3 of the constructor's size:
  //   s = I * exposure_gain * white_balance[c] * V(x, y),  out = clamp(round(s + n)),
  //   n ~ N(0, read^2 + shot_gain * s),
  // V the vignetting profile (sensor_model.cc). One pass over a precomputed gain map and a sigma
  // table by signal level; the normal samples come from a fixed table of N(0,1) quantiles indexed
  // by a xorshift generator (four 16-bit indices per 64-bit draw). Each call draws fresh noise;
  // the sequence of frames is a function of the seed. No allocation.
  void apply(cv::Mat& bgr);
  bool isIdentity() const { return identity_; }
  const SensorParams& params() const { return params_; }

 private:
  SensorParams params_;
  cv::Size size_;
  bool identity_ = true;
  bool noiseless_ = true;
  std::vector<float> gain_;       // per pixel and channel: exposure * white balance * vignetting
  std::vector<float> sigma_lut_;  // noise sigma by rounded signal level
  uint64_t state_ = 0;            // xorshift64* state
};

// The relative brightness V(x, y) in [1 - vignetting, 1] at pixel centre (x + 0.5, y + 0.5):
// cos^4 of an effective off-axis angle, 1 / (1 + a rho^2)^2, rho the distance from the image
// centre over the distance to the corner pixels' centres, a such that V = 1 - vignetting there.
double vignettingFactor(double vignetting, cv::Size size, int x, int y);

}  // namespace smart
