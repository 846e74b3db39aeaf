// VergenceEvaluation: `smart eval vergence`. Runs the closed loop on the hand-made scenes and N
// generated ones, scores every fixation against the simulator's ground truth with the issue's
// bars (cards: vergence and depth error; round objects: pointing error; verification; speed),
// and writes summary.json, results.md and PNG plots.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "camera/camera_model.h"
#include "controllers/vergence_controller.h"
#include "eval/eval_shard.h"
#include "eval/run_log.h"
#include "head/head_defaults.h"

namespace smart {

struct VergenceEvalOptions {
  int generated_scenes = 20;
  uint64_t seed = 1;
  int fixations_per_scene = 5;
  int max_frames_per_scene = 500;
  bool include_hand_made = true;
  std::vector<std::filesystem::path> extra_scenes;  // instead of / besides the hand-made ones
  int width = kDefaultImageWidth, height = kDefaultImageHeight;
  double baseline_m = kDefaultBaselineM;  // the simulated head's (SimHeadOptions::baseline_m)
  std::string model = "icos-ica";
  std::filesystem::path out_dir;  // empty: nothing written
  bool plots = true;
  VergenceParams params;
  SaliencyParams saliency;  // its model is replaced by `model`
  nlohmann::json config;    // the full configuration, recorded in summary.json
  // Non-empty: drive the firmware over this serial port (the bench's pseudo-terminal or the real
  // head) and render each scene at the angles it reports, instead of simulating the head.
  std::string serial_port;
  int baud = kDefaultBaud;
  CameraModelParams camera;  // the simulated eyes' camera model (the same pair in every scene)
  std::string calibration;   // non-empty: the controller sees the head through this file
  // A part of the work (`--shard K/N`): only the scenes it owns are run, and out_dir receives
  // vergence-part-K-of-N.json for `smart eval merge` instead of the summary, table and plots.
  EvalShard shard;
};

struct ScoredFixation {
  std::string scene;
  FixationRecord record;
  bool same_object = false;  // both eyes' axes on the same object
  bool monocular = false;    // the left eye's object is not visible to the right eye at all
  std::string kind;          // "card", "round" or "other" (by object class)
};

struct VergenceMetrics {
  int scenes = 0, fixations = 0, rejections = 0, frames = 0;
  double wall_s = 0;
  double verified_same_object = 0;  // share of fixations
  int monocular_fixations = 0;
  int card_fixations = 0, round_fixations = 0, depth_fixations = 0;
  double card_vergence_median_deg = NAN, card_vergence_p95_deg = NAN;
  double card_depth_error_median = NAN;  // relative, cards at 0.4-2.5 m
  double round_pointing_median_deg = NAN;
  double round_pointing_p25_deg = NAN, round_pointing_p75_deg = NAN;  // the spread around it
  double convergence_median_ms = NAN;
  double first5_distinct_share = NAN;  // scenes whose first 5 fixations are on 5 objects
  int scenes_short_of_5 = 0;           // scenes that made fewer than 5 fixations (not among them)
  double frames_per_wall_s = 0;
  StageTimes stage_median;  // over all frames of all scenes
};

// One scene's fixations in order and whether its first five were on five different objects.
struct SceneOutcome {
  std::string scene;
  std::vector<std::string> objects;  // per fixation, the object under the left eye's axis
  std::vector<bool> same_object;     // per fixation, both axes on it
  std::string first5_shortfall;      // why not ("" when they were)
};

// Why the first five of a scene's fixated objects ("" for the background) are not five different
// objects: "" when they are; else the first background fixation, the first repeat, or how few
// fixations there were, in that order.
std::string firstFiveShortfall(const std::vector<std::string>& objects);

// Per scene, in the order of scene_names (stems; a scene without fixations is listed too).
std::vector<SceneOutcome> sceneOutcomes(const std::vector<std::string>& scene_names,
                                        const std::vector<ScoredFixation>& fixations);

// The bars a run is held to: issue 5's through the ideal camera; through a camera model the
// convergence bar allows the latency (250 ms with frames late) and at least 45 control frames a
// second, and the harsh preset is held within twice each bar (docs/STEREO.md).
struct VergenceBars {
  double same_object = 0.95, card_median_deg = 0.1, card_p95_deg = 0.25, depth_error = 0.02;
  double pointing_deg = 0.3, convergence_ms = 200, frames_per_s = 30;
  std::string camera = "ideal";  // the camera model's preset name
  bool calibrated = false;
};
VergenceBars vergenceBars(const CameraModelParams& camera, bool calibrated);

struct VergenceEvalResult {
  VergenceMetrics metrics;
  VergenceBars bars;
  std::vector<ScoredFixation> fixations;
  std::vector<SceneOutcome> scenes;
  nlohmann::json config;  // what it ran with (VergenceEvalOptions::config)
  nlohmann::json json() const;
  std::string markdown() const;  // the table with the bars and pass/fail
};

// One scene's closed-loop run: its fixations, scored, and the loop's summary (frames, times).
struct VergenceSceneRun {
  std::string scene;  // the scene file's stem
  std::vector<ScoredFixation> fixations;
  RunSummary summary;
};

// The result over `runs` (in the order of scene_names, each scene at most once; a scene without
// a run counts as one without fixations) and, when out_dir is not empty, summary.json,
// results.md and the plots written there. What evaluateVergence does after the runs, and what
// `smart eval merge` does with the parts' runs.
VergenceEvalResult finishVergenceEval(const std::vector<std::string>& scene_names,
                                      const std::vector<VergenceSceneRun>& runs,
                                      const VergenceBars& bars, const nlohmann::json& config,
                                      const std::filesystem::path& out_dir, bool plots);

// How many scenes the work has (hand-made, --scene files, generated): what --shard divides.
int vergenceWorkSize(const VergenceEvalOptions& options);

// progress(i, n, scene, metrics so far) is called after each scene. With a shard that is not the
// whole work the result covers the part's own scenes, and out_dir gets the part file only.
VergenceEvalResult evaluateVergence(
    const VergenceEvalOptions& options,
    const std::function<void(int, int, const std::string&, const VergenceMetrics&)>& progress = {});

// One scene: the closed loop from the rest pose until fixations_per_scene fixations or
// max_frames_per_scene frames; every fixation scored. summary may be null.
std::vector<ScoredFixation> runVergenceScene(const std::filesystem::path& scene,
                                             const VergenceEvalOptions& options,
                                             RunSummary* summary);

// Scores the fixations of `scenes` scenes (used by the regression tests on their own short runs).
VergenceMetrics scoreFixations(const std::vector<ScoredFixation>& fixations, int scenes);

}  // namespace smart
