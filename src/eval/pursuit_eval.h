// PursuitEvaluation: `smart eval pursuit`. Generated motion scenes (a ball on a sinusoid in
// azimuth or elevation, or approaching and receding) and hand-made ones run through the closed
// loop for a fixed time; each trial is scored against the simulator's ground truth: position and
// vergence error, gain and phase, catch-up saccades, time to acquire and share held.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "camera/camera_model.h"
#include "controllers/vergence_params.h"
#include "head/head_defaults.h"
#include "saliency/saliency_params.h"

namespace smart {

// A generated trial's motion. Sine: the target's direction swings about the straight-ahead one at
// a distance; approach: it moves along a line of sight between near and far at a speed.
struct PursuitTrialSpec {
  std::string kind;          // "sine_azimuth", "sine_elevation", "approach"; "walk", "" (hand-made)
  double frequency_hz = 0;   // sines
  double amplitude_deg = 0;  // sines
  double distance_m = 0;     // sines: the distance; approach: unused
  double near_m = 0.5, far_m = 2.5, speed_m_s = 0.5;  // approach
  double direction_deg = 0;                           // approach: the line's azimuth
  bool textured = false;  // the ball checkered (template track) or plain (blob track)
  uint64_t seed = 0;
  std::string name;  // scene file stem
};

// The trials of one evaluation: per seed, a sine in azimuth at each of 0.2, 0.5 and 1 Hz, one in
// elevation at 0.5 Hz (amplitudes up to 15 and 8 degrees and 30 degree/s at the peak), and an
// approach-and-recede at 0.5 m/s between 0.5 and 2.5 m; distances 0.5-2.5 m drawn per trial.
std::vector<PursuitTrialSpec> pursuitTrials(int seeds, uint64_t first_seed);
// The MJCF text of a trial's scene (head_include: the head model's path from the scene file).
std::string pursuitSceneXml(const PursuitTrialSpec& trial, const std::string& head_include);
// Writes a trial's scene as dir/NAME.xml (atomically, the head model included by its path from
// there) and returns the file.
std::filesystem::path writePursuitScene(const std::filesystem::path& dir,
                                        const PursuitTrialSpec& trial);

struct PursuitEvalOptions {
  int seeds = 2;  // trial sets (5 trials each)
  uint64_t seed = 1;
  // Simulated seconds per trial; 0: 1.5 s plus two periods of the motion (at least 3 s; an
  // approach: one way there and back).
  double duration_s = 0;
  // Generated walking-person trials per seed (sim/walker_scene.h: WalkerScene), after the
  // balls, each run until its walker stands at its end (plus half a second), scored by the
  // walking person's bars.
  int walkers = 1;
  std::vector<std::string> scenes;  // hand-made motion scenes run too (their movers the targets)
  double scene_duration_s = 8;
  std::string model = "icos-ica";
  int width = kDefaultImageWidth, height = kDefaultImageHeight;
  double baseline_m = kDefaultBaselineM;
  VergenceParams params;
  SaliencyParams saliency;
  CameraModelParams camera;
  std::string calibration;
  // Non-empty: drive the firmware over this serial port (the simavr bench's pseudo-terminal or
  // the real head), each trial's scene rendered at the angles and clock it reports.
  std::string serial_port;
  int baud = kDefaultBaud;
  nlohmann::json config;          // recorded in summary.json
  std::filesystem::path out_dir;  // empty: nothing written (the scenes go to a temporary folder)
  bool plots = true;
  void validate() const;
};

// One trial's scores (angles in degrees; NaN where a measure does not apply or nothing was
// scored). The scored window runs from one second after the target was first acquired to the end.
struct PursuitTrialResult {
  PursuitTrialSpec spec;
  std::string scene, target;
  double duration_s = 0;
  double acquire_s = NAN;  // time of the first pursuit start on the target
  double held_share = 0;   // of the frames after acquisition, those with both eyes within 1 deg
  // The longest stretch after acquisition with the target not held (s): every loss, an
  // occlusion's included, was made up within this (the walker's re-acquisition bar).
  double longest_unheld_s = NAN;
  double rms_error_deg[2] = {NAN, NAN}, max_error_deg[2] = {NAN, NAN};  // per eye, scored window
  double gain = NAN, phase_lag_deg = NAN;  // sines: gaze against target at the frequency
  double vergence_rms_deg = NAN;           // on the target's surface (FixationTruth)
  double depth_rms_share = NAN;            // the loop's depth estimate against the truth
  double catch_ups_per_s = NAN;
  int pursuits = 0, losses = 0, scored_frames = 0;
  double frames_per_wall_s = 0;
  // Time series for the plots: t, target and gaze azimuth and elevation (deg), both eyes' errors.
  std::vector<double> t, target_az, gaze_az, target_el, gaze_el, error_l, error_r;
  nlohmann::json json() const;
};

struct PursuitBars {
  double rms_deg = 0.25, max_deg = 1.0, gain_low = 0.95, gain_high = 1.05;
  double phase_lag_deg = 5;  // at 0.5 Hz
  double vergence_rms_deg = 0.2, depth_rms_share = 0.03;
  // A walking figure (a hand-made scene whose target has a gait): held this share of the time
  // after its acquisition, within walk_rms_deg RMS of its target point (the walker's body frame),
  // and held again within walk_reacquire_s after every loss (an occlusion by a table object's).
  double walk_held_share = 0.95, walk_rms_deg = 0.5, walk_reacquire_s = 0.5;
  // Through the firmware (issue 27: "within twice the simulator's figures"): every error bar
  // and the gain's and phase's tolerances twice the simulator's; the held share as it is.
  static PursuitBars throughTheFirmware();
};

struct PursuitEvalResult {
  std::vector<PursuitTrialResult> trials;
  PursuitBars bars;
  nlohmann::json config;
  double wall_s = 0;
  std::string serial_port;  // non-empty: the trials ran through the firmware on this port
  // Whether every trial of its kind passes its bars (sines: rms, max, gain, phase at 0.5 Hz;
  // approach: vergence and depth), and the first failure's words.
  bool passes() const;
  std::vector<std::string> failures() const;
  nlohmann::json json() const;
  std::string markdown() const;
};

// One trial: the closed loop on scene for duration_s of simulated time, scored against the
// simulator's truth of the body `target` (spec: how it moves; an empty kind for a hand-made
// scene, which has no bars).
PursuitTrialResult runPursuitTrial(const std::filesystem::path& scene, const PursuitTrialSpec& spec,
                                   const std::string& target, double duration_s,
                                   const PursuitEvalOptions& options);
// failures() of one trial alone.
// The longest stretch (s) from time from_s on with either eye's error (deg, per frame at t) 1
// degree or more: from its first frame not held to the next held one, or to the last frame.
double longestUnheldS(const std::vector<double>& t, const std::vector<double>& error_l,
                      const std::vector<double>& error_r, double from_s);

std::vector<std::string> pursuitTrialFailures(const PursuitTrialResult& trial,
                                              const PursuitBars& bars = {});

// progress(i, n, trial name) before each trial.
PursuitEvalResult evaluatePursuit(
    const PursuitEvalOptions& options,
    const std::function<void(int, int, const std::string&)>& progress = {});

// The gain and phase lag (deg, positive: y lags x) of y against x at frequency f, from
// least-squares fits of a sine, a cosine and a constant to each. NaN for fewer than 4 samples.
void gainAndPhase(const std::vector<double>& t, const std::vector<double>& x,
                  const std::vector<double>& y, double frequency_hz, double& gain,
                  double& phase_lag_deg);

}  // namespace smart
