#include "camera/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace smart {
namespace {

std::string sensorNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// splitmix64 (Steele, Lea, Flood 2014): every output bit is well mixed, so one draw gives four
// 16-bit table indices.
inline uint64_t sensorSplitMix(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Inverse of the standard normal CDF: Acklam's rational approximation (relative error 1.2e-9)
// refined by one Halley step on erfc.
double inverseNormalCdf(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double p_low = 0.02425;
  double x;
  if (p < p_low) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p <= 1 - p_low) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  } else {
    const double q = std::sqrt(-2 * std::log(1 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2 * M_PI) * std::exp(0.5 * x * x);
  return x - u / (1 + 0.5 * x * u);
}

// 65536 N(0,1) quantiles at (k + 0.5) / 65536, scaled to unit variance (the tails beyond 4.2
// sigma are cut): a uniform index into it is a normal sample up to that truncation. 256 KB, so
// it stays in L2 cache; built once per process.
constexpr int kNormalTableBits = 16;
constexpr int kNormalTableSize = 1 << kNormalTableBits;

const std::vector<float>& normalTable() {
  static const std::vector<float> table = [] {
    std::vector<double> q(kNormalTableSize);
    for (int k = 0; k < kNormalTableSize / 2; ++k) {
      q[k] = inverseNormalCdf((k + 0.5) / kNormalTableSize);
      q[kNormalTableSize - 1 - k] = -q[k];
    }
    double var = 0;
    for (double v : q) var += v * v;
    const double scale = 1.0 / std::sqrt(var / kNormalTableSize);
    std::vector<float> t(kNormalTableSize);
    for (int k = 0; k < kNormalTableSize; ++k) t[k] = static_cast<float>(q[k] * scale);
    return t;
  }();
  return table;
}

inline uint8_t sensorRoundClamp(float v) {
  v = std::min(255.0f, std::max(0.0f, v));
  return static_cast<uint8_t>(v + 0.5f);
}

}  // namespace

void validate(const SensorParams& p, const std::string& what) {
  auto check = [&](bool ok, const char* field, const char* expected, double value) {
    if (!ok || !std::isfinite(value)) {
      throw SmartError(what + "." + field + " must be " + expected + ", got " +
                       sensorNumber(value));
    }
  };
  check(p.read_noise_sigma >= 0, "read_noise_sigma", ">= 0 (grey levels)", p.read_noise_sigma);
  check(p.shot_noise_gain >= 0, "shot_noise_gain", ">= 0 (grey levels)", p.shot_noise_gain);
  check(p.vignetting >= 0 && p.vignetting < 1, "vignetting", "in [0, 1)", p.vignetting);
  check(p.exposure_gain > 0, "exposure_gain", "> 0", p.exposure_gain);
  static const char* kWb[] = {"white_balance_bgr[0]", "white_balance_bgr[1]",
                              "white_balance_bgr[2]"};
  for (int c = 0; c < 3; ++c) {
    check(p.white_balance_bgr[c] > 0, kWb[c], "> 0", p.white_balance_bgr[c]);
  }
}

double vignettingFactor(double vignetting, cv::Size size, int x, int y) {
  if (vignetting == 0) return 1.0;
  const double hx = 0.5 * size.width, hy = 0.5 * size.height;
  const double corner2 = (hx - 0.5) * (hx - 0.5) + (hy - 0.5) * (hy - 0.5);
  if (!(corner2 > 0)) return 1.0;
  const double dx = x + 0.5 - hx, dy = y + 0.5 - hy;
  const double rho2 = (dx * dx + dy * dy) / corner2;
  const double a = 1.0 / std::sqrt(1.0 - vignetting) - 1.0;
  const double s = 1.0 + a * rho2;
  return 1.0 / (s * s);
}

SensorModel::SensorModel(const SensorParams& p, cv::Size size, uint64_t seed)
    : params_(p), size_(size) {
  validate(p, "sensor");
  require(size.width > 0 && size.height > 0, "sensor size must be positive, got " +
                                                 std::to_string(size.width) + "x" +
                                                 std::to_string(size.height));
  noiseless_ = p.read_noise_sigma == 0 && p.shot_noise_gain == 0;
  identity_ = noiseless_ && p.vignetting == 0 && p.exposure_gain == 1 &&
              p.white_balance_bgr[0] == 1 && p.white_balance_bgr[1] == 1 &&
              p.white_balance_bgr[2] == 1;
  uint64_t mix = seed;
  state_ = sensorSplitMix(mix);

  gain_.resize(size_t(size.width) * size.height * 3);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double v = vignettingFactor(p.vignetting, size, x, y);
      for (int c = 0; c < 3; ++c) {
        gain_[(size_t(y) * size.width + x) * 3 + c] =
            static_cast<float>(p.exposure_gain * p.white_balance_bgr[c] * v);
      }
    }
  }
  const double max_gain = *std::max_element(gain_.begin(), gain_.end());
  sigma_lut_.resize(static_cast<size_t>(std::ceil(255.0 * max_gain)) + 2);
  for (size_t level = 0; level < sigma_lut_.size(); ++level) {
    sigma_lut_[level] = static_cast<float>(
        std::sqrt(p.read_noise_sigma * p.read_noise_sigma + p.shot_noise_gain * double(level)));
  }
  if (!noiseless_) normalTable();  // built here, not in the first apply()
}

void SensorModel::apply(cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3 || bgr.size() != size_) {
    throw SmartError("SensorModel::apply: the image must be CV_8UC3 of " +
                     std::to_string(size_.width) + "x" + std::to_string(size_.height) +
                     ", got type " + std::to_string(bgr.type()) + " of " +
                     std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows));
  }
  if (identity_) return;
  const int n = size_.width * 3;
  const float* table = normalTable().data();
  const float* lut = sigma_lut_.data();
  const int lut_max = static_cast<int>(sigma_lut_.size()) - 1;
  for (int y = 0; y < size_.height; ++y) {
    uint8_t* row = bgr.ptr<uint8_t>(y);
    const float* g = gain_.data() + size_t(y) * n;
    if (noiseless_) {
      for (int k = 0; k < n; ++k) row[k] = sensorRoundClamp(row[k] * g[k]);
      continue;
    }
    for (int k = 0; k < n; k += 4) {
      const uint64_t r = sensorSplitMix(state_);
      const int m = std::min(4, n - k);
      for (int t = 0; t < m; ++t) {
        const float s = row[k + t] * g[k + t];
        const int level = std::min(static_cast<int>(s + 0.5f), lut_max);
        const float z = table[(r >> (kNormalTableBits * t)) & (kNormalTableSize - 1)];
        row[k + t] = sensorRoundClamp(s + lut[level] * z);
      }
    }
  }
}

}  // namespace smart
