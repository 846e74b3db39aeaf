#include "camera/camera_model.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace smart {
namespace {

std::string modelNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// The draw's generator: splitmix64 and a 53-bit uniform in [0, 1), so the values are the same
// with every standard library.
class ModelRng {
 public:
  explicit ModelRng(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform in [-a, a]; exactly 0 for a = 0.
  double symmetric(double a) { return a * (2.0 * uniform01() - 1.0); }

 private:
  uint64_t state_;
};

constexpr double kDegToRad = M_PI / 180.0;

nlohmann::json eyeJson(const EyeCameraTruth& e) {
  const PinholeCamera& c = e.lens.pinhole;
  const LensDistortion& d = e.lens.distortion;
  const cv::Matx33d K = e.lens.opencvK();
  nlohmann::json j;
  j["width"] = c.width;
  j["height"] = c.height;
  j["intrinsics_continuous"] = {
      {"convention", "continuous: pixel (i, j) spans [i, i+1), an ideal camera has cx = width/2"},
      {"fx", c.fx},
      {"fy", c.fy},
      {"cx", c.cx},
      {"cy", c.cy}};
  j["intrinsics_opencv"] = {
      {"convention", "OpenCV: pixel centres at integers, cx = continuous cx - 0.5"},
      {"fx", K(0, 0)},
      {"fy", K(1, 1)},
      {"cx", K(0, 2)},
      {"cy", K(1, 2)},
      {"K",
       {{K(0, 0), K(0, 1), K(0, 2)}, {K(1, 0), K(1, 1), K(1, 2)}, {K(2, 0), K(2, 1), K(2, 2)}}},
      {"D_k1_k2_p1_p2_k3", {d.k1, d.k2, d.p1, d.p2, d.k3}}};
  j["distortion"] = {{"k1", d.k1}, {"k2", d.k2}, {"k3", d.k3}, {"p1", d.p1}, {"p2", d.p2}};
  j["sensor"] = {{"read_noise_sigma", e.sensor.read_noise_sigma},
                 {"shot_noise_gain", e.sensor.shot_noise_gain},
                 {"vignetting", e.sensor.vignetting},
                 {"exposure_gain", e.sensor.exposure_gain},
                 {"white_balance_bgr",
                  {e.sensor.white_balance_bgr[0], e.sensor.white_balance_bgr[1],
                   e.sensor.white_balance_bgr[2]}}};
  j["zero_offset_deg"] = e.zero_offset_rad / kDegToRad;
  j["pitch_offset_deg"] = e.pitch_offset_rad / kDegToRad;
  return j;
}

}  // namespace

CameraModelParams cameraPreset(const std::string& name) {
  CameraModelParams p;
  p.preset = name;
  if (name == "ideal") return p;
  if (name == "typical") {
    p.focal_error = 0.02;
    p.principal_offset_px = 4;
    p.k1 = -0.25;
    p.k2 = 0.06;
    p.k3 = 0;
    p.p1 = 0.001;
    p.p2 = 0.001;
    p.distortion_spread = 0.1;
    p.read_noise_sigma = 2;
    p.shot_noise_gain = 0.02;
    p.vignetting = 0.25;
    p.exposure_difference = 0.10;
    p.white_balance_difference = 0.06;
    p.exposure_time_s = 0.010;
    p.latency_frames = 1;
    p.zero_offset_max_deg = 0.3;
    p.vertical_misalignment_max_deg = 0.2;
    return p;
  }
  if (name == "harsh") {
    p.focal_error = 0.04;
    p.principal_offset_px = 8;
    p.k1 = -0.45;
    p.k2 = 0.15;
    p.k3 = 0;
    p.p1 = 0.002;
    p.p2 = 0.002;
    p.distortion_spread = 0.15;
    p.read_noise_sigma = 4;
    p.shot_noise_gain = 0.04;
    p.vignetting = 0.45;
    p.exposure_difference = 0.20;
    p.white_balance_difference = 0.12;
    p.exposure_time_s = 0.020;
    p.latency_frames = 2;
    p.zero_offset_max_deg = 0.6;
    p.vertical_misalignment_max_deg = 0.4;
    return p;
  }
  throw SmartError("camera preset '" + name +
                   "' is unknown; expected one of ideal, typical, harsh");
}

bool isIdeal(const CameraModelParams& p) {
  return p.focal_error == 0 && p.principal_offset_px == 0 && p.k1 == 0 && p.k2 == 0 && p.k3 == 0 &&
         p.p1 == 0 && p.p2 == 0 && p.read_noise_sigma == 0 && p.shot_noise_gain == 0 &&
         p.vignetting == 0 && p.exposure_difference == 0 && p.white_balance_difference == 0 &&
         p.exposure_time_s == 0 && p.latency_frames == 0 && p.zero_offset_max_deg == 0 &&
         p.vertical_misalignment_max_deg == 0;
}

void validate(const CameraModelParams& p, const std::string& source) {
  auto check = [&](bool ok, const char* field, const char* expected, double value) {
    if (!ok || !std::isfinite(value)) {
      throw SmartError(source + ": camera." + field + " must be " + expected + ", got " +
                       modelNumber(value));
    }
  };
  check(p.focal_error >= 0 && p.focal_error < 0.5, "focal_error", "in [0, 0.5)", p.focal_error);
  check(p.principal_offset_px >= 0, "principal_offset_px", ">= 0 (pixels)", p.principal_offset_px);
  check(true, "k1", "finite", p.k1);
  check(true, "k2", "finite", p.k2);
  check(true, "k3", "finite", p.k3);
  check(true, "p1", "finite", p.p1);
  check(true, "p2", "finite", p.p2);
  check(p.distortion_spread >= 0 && p.distortion_spread < 1, "distortion_spread", "in [0, 1)",
        p.distortion_spread);
  check(p.read_noise_sigma >= 0, "read_noise_sigma", ">= 0 (grey levels)", p.read_noise_sigma);
  check(p.shot_noise_gain >= 0, "shot_noise_gain", ">= 0 (grey levels)", p.shot_noise_gain);
  check(p.vignetting >= 0 && p.vignetting < 1, "vignetting", "in [0, 1)", p.vignetting);
  check(p.exposure_difference >= 0 && p.exposure_difference <= 1, "exposure_difference",
        "in [0, 1]", p.exposure_difference);
  check(p.white_balance_difference >= 0 && p.white_balance_difference <= 1,
        "white_balance_difference", "in [0, 1]", p.white_balance_difference);
  check(p.exposure_time_s >= 0 && p.exposure_time_s <= 1, "exposure_time_s", "in [0, 1] s",
        p.exposure_time_s);
  check(p.latency_frames >= 0 && p.latency_frames <= 100, "latency_frames", "in [0, 100]",
        p.latency_frames);
  check(p.zero_offset_max_deg >= 0 && p.zero_offset_max_deg <= 10, "zero_offset_max_deg",
        "in [0, 10] degrees", p.zero_offset_max_deg);
  check(p.vertical_misalignment_max_deg >= 0 && p.vertical_misalignment_max_deg <= 10,
        "vertical_misalignment_max_deg", "in [0, 10] degrees", p.vertical_misalignment_max_deg);
}

CameraPairTruth drawCameraPair(const CameraModelParams& p, const PinholeCamera& nominal) {
  validate(p, "camera preset " + p.preset);
  require(nominal.width > 0 && nominal.height > 0 && nominal.fx > 0 && nominal.fy > 0,
          "drawCameraPair: the nominal camera needs a positive size and focal length");
  ModelRng rng(p.seed);
  CameraPairTruth t;
  t.exposure_time_s = p.exposure_time_s;
  t.latency_frames = p.latency_frames;
  t.preset = p.preset;
  t.seed = p.seed;
  // Which eye is the brighter one; the gains are then exactly 1 + a/2 and 1 - a/2.
  const double brighter = rng.uniform01() < 0.5 ? 1.0 : -1.0;
  for (int e = 0; e < 2; ++e) {
    EyeCameraTruth& eye = t.eye[e];
    PinholeCamera& c = eye.lens.pinhole;
    c = nominal;
    c.fx = nominal.fx * (1.0 + rng.symmetric(p.focal_error));
    c.fy = nominal.fy * (1.0 + rng.symmetric(p.focal_error));
    c.cx = nominal.cx + rng.symmetric(p.principal_offset_px);
    c.cy = nominal.cy + rng.symmetric(p.principal_offset_px);
    LensDistortion& d = eye.lens.distortion;
    d.k1 = p.k1 * (1.0 + rng.symmetric(p.distortion_spread));
    d.k2 = p.k2 * (1.0 + rng.symmetric(p.distortion_spread));
    d.k3 = p.k3 * (1.0 + rng.symmetric(p.distortion_spread));
    d.p1 = p.p1 + rng.symmetric(std::abs(p.p1));
    d.p2 = p.p2 + rng.symmetric(std::abs(p.p2));
    eye.sensor.read_noise_sigma = p.read_noise_sigma;
    eye.sensor.shot_noise_gain = p.shot_noise_gain;
    eye.sensor.vignetting = p.vignetting;
    eye.sensor.exposure_gain = 1.0 + (e == 0 ? 1.0 : -1.0) * brighter * 0.5 * p.exposure_difference;
    for (double& wb : eye.sensor.white_balance_bgr) {
      wb = 1.0 + rng.symmetric(0.5 * p.white_balance_difference);
    }
    eye.zero_offset_rad = rng.symmetric(p.zero_offset_max_deg) * kDegToRad;
    eye.pitch_offset_rad = rng.symmetric(0.5 * p.vertical_misalignment_max_deg) * kDegToRad;
    const std::string name = e == 0 ? "camera.left" : "camera.right";
    validate(eye.sensor, name);
    requireUnfolded(eye.lens, name + ".k1");
  }
  return t;
}

uint64_t eyeNoiseSeed(uint64_t seed, int eye) {
  require(eye == 0 || eye == 1,
          "eyeNoiseSeed: eye must be 0 (left) or 1 (right), got " + std::to_string(eye));
  ModelRng rng(seed ^ (0xD1B54A32D192ED03ull * uint64_t(eye + 1)));
  return rng.next();
}

nlohmann::json toJson(const CameraPairTruth& t) {
  return {{"preset", t.preset},
          {"seed", t.seed},
          {"exposure_time_s", t.exposure_time_s},
          {"latency_frames", t.latency_frames},
          {"left", eyeJson(t.eye[0])},
          {"right", eyeJson(t.eye[1])}};
}

}  // namespace smart
