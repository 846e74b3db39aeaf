// CameraModel: the presets of an imperfect stereo camera pair and the per-eye draw of its true
// parameters; parameters (a preset or a JSON file) + the nominal pinhole in, both eyes' truth out.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "camera/lens_model.h"
#include "camera/sensor_model.h"
#include "core/pinhole_camera.h"

namespace smart {

struct CameraModelParams {  // what a preset or a `--camera FILE` (JSON) sets
  std::string preset = "ideal";
  double focal_error = 0;          // fx/f0 - 1 and fy/f0 - 1 each drawn uniformly in [-a, a]
  double principal_offset_px = 0;  // cx, cy offsets from the centre drawn uniformly in [-a, a]
  double k1 = 0, k2 = 0, k3 = 0, p1 = 0, p2 = 0;  // nominal lens
  // Per-eye relative spread of k1, k2, k3: k (1 + u), u uniform in [-a, a]; p1, p2 are drawn
  // uniformly in p +- |p| whatever a is.
  double distortion_spread = 0;
  double read_noise_sigma = 0, shot_noise_gain = 0, vignetting = 0;
  double exposure_difference = 0;       // eyes' exposure gains 1 +- a/2 (which is brighter drawn)
  double white_balance_difference = 0;  // per eye per channel gain 1 +- a/2 drawn uniformly
  double exposure_time_s = 0;           // motion blur
  int latency_frames = 0;  // the image of control frame t shows the head at frame t - latency
  double zero_offset_max_deg = 0;  // each eye's encoder zero offset drawn uniformly in [-a, a]
  // Each eye's pitch offset drawn uniformly in [-a/2, a/2] (the rows' difference is up to a).
  double vertical_misalignment_max_deg = 0;
  uint64_t seed = 1;
};

// ideal (all zero), typical, harsh (docs/CAMERAS.md); unknown names -> SmartError listing the
// three.
CameraModelParams cameraPreset(const std::string& name);
// Whether p changes nothing of the model's pinhole (every effect zero, whatever its name).
bool isIdeal(const CameraModelParams& p);
// Negative noise, vignetting >= 1, latency < 0 ... -> SmartError naming
// source and the field.
void validate(const CameraModelParams& p, const std::string& source);

struct EyeCameraTruth {
  LensModel lens;
  SensorParams sensor;
  double zero_offset_rad = 0;   // true eye pan = encoder angle + this
  double pitch_offset_rad = 0;  // camera pitched about its x axis relative to the head (positive:
                                // looks down, +y image)
};

struct CameraPairTruth {
  std::array<EyeCameraTruth, 2> eye;  // [0] left, [1] right
  double exposure_time_s = 0;
  int latency_frames = 0;
  std::string preset;
  uint64_t seed = 0;
};

// Draws both eyes from the params around the nominal camera (the model's ideal pinhole), left eye
// first, each field in the order of CameraModelParams; deterministic in seed (splitmix64 and
// its own uniform mapping, no STL distribution). Validates, and calls requireUnfolded per eye
// ("camera.left.k1", "camera.right.k1").
CameraPairTruth drawCameraPair(const CameraModelParams& p, const PinholeCamera& nominal);
// The seed of eye e's SensorModel (0 left, 1 right): distinct per eye, so the two images never
// carry the same noise (which a stereo matcher would take for texture at zero disparity).
uint64_t eyeNoiseSeed(uint64_t seed, int eye);
// Every true parameter: fx fy cx cy in both conventions (each named), k1..p2, sensor, offsets in
// degrees, latency, exposure.
nlohmann::json toJson(const CameraPairTruth& t);

}  // namespace smart
