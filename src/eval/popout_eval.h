// PopoutEvaluation: `smart eval popout`, the paper's Fig. 14 (section 4.2.3). The closed loop runs
// on N generated scenes with and without the stereo SM's depth term S*exp(-z/tau); per condition:
// the rank correlation between fixation order and true depth, and the share of scenes whose first
// fixation is on the nearest object (ground truth). JSON, Markdown and Fig. 14.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "camera/camera_model.h"
#include "controllers/vergence_params.h"
#include "eval/eval_shard.h"
#include "eval/paper_scenes.h"
#include "head/head_defaults.h"
#include "saliency/saliency_params.h"
#include "stereo/landmark_selector.h"

namespace smart {

struct PopoutOptions {
  int scenes = 20;
  uint64_t seed = 1;  // scene i: generated with seed + i
  int objects = 8;
  int fixations = 5;  // per scene and condition
  int max_frames = 500;
  double tau_m = LandmarkParams{}.tau_m;  // the depth term's constant in "with"
  // Master-eye regions the depth term chooses among (LandmarkParams::master_regions; the
  // controller's default unless changed).
  int master_regions = LandmarkParams{}.master_regions;
  std::string model = "icos-ica";
  int width = kDefaultImageWidth, height = kDefaultImageHeight;
  double baseline_m = kDefaultBaselineM;
  VergenceParams params;          // the closed loop's, tau_m and master_regions set from above
  SaliencyParams saliency;        // its model is replaced by `model`
  nlohmann::json config;          // the full configuration, recorded in popout.json
  std::filesystem::path out_dir;  // empty: nothing written
  void validate() const;
  CameraModelParams camera;  // the simulated eyes' camera model (ideal: the pinhole)
  std::string calibration;   // non-empty: the images rectified through this file (smart calibrate)
  // A part of the work (`--shard K/N`): only the scenes it owns; out_dir receives
  // popout-part-K-of-N.json (and Fig. 14 from the part that owns scene 0).
  EvalShard shard;
};

// The two conditions, as named in popout.json, its parts and Fig. 14.
inline constexpr const char* kWithDepthTerm = "with_depth_term";
inline constexpr const char* kWithoutDepthTerm = "without_depth_term";

struct PopoutCondition {
  std::string name;  // kWithDepthTerm or kWithoutDepthTerm
  double tau_m = 0;  // infinity: exp(-z/tau) = 1
  int fixations = 0;
  int scenes_with_fixation = 0;
  int first_on_nearest = 0;
  double first_on_nearest_share = 0;   // of all scenes
  int first_on_two_nearest = 0;        // first fixation on the nearest or second-nearest object
  int correlated_scenes = 0;           // scenes with >= 3 fixations of known depth
  double rank_correlation_mean = NAN;  // mean over those scenes of Spearman(order, depth)
  double first_depth_median_m = NAN;   // true depth of the first fixation
  double wall_s = 0;
};

// One scene's closed loop under one condition: the fixated objects in order ("" = not known),
// the true depth of the first fixation (NaN: none, or not known), Spearman's correlation of
// fixation order and true depth over its fixations of known depth (NaN: fewer than 3, or no
// spread), and its wall time.
struct PopoutSceneRun {
  std::vector<std::string> fixated;
  double first_depth_m = NAN;
  double rank_correlation = NAN;
  double wall_s = 0;
};

struct PopoutScene {
  std::string nearest;                // nearestVisibleObject at the rest pose
  std::vector<std::string> by_depth;  // visibleObjectsByDepth
  PopoutSceneRun with_depth, without_depth;
};

struct PopoutResult {
  int scenes = 0;
  int master_regions = 0;
  std::vector<PopoutScene> per_scene;
  PopoutCondition with_depth, without_depth;
  nlohmann::json config;  // PopoutOptions::config
  nlohmann::json json() const;
  std::string markdown() const;
};

// Spearman's rank correlation of a and b (same length, >= 2; tied values get their mean rank).
// NaN when either has no spread.
double spearmanRankCorrelation(const std::vector<double>& a, const std::vector<double>& b);

// The objects both eyes see at the rest pose, nearest first: per object the median of its
// left-eye depth pixels, among objects with at least min_pixels pixels in each eye's segmentation.
std::vector<std::string> visibleObjectsByDepth(const RenderedView& view, int min_pixels = 30);
// The first of them, or "" if none.
std::string nearestVisibleObject(const RenderedView& view, int min_pixels = 30);

// progress(condition, i, n) after each scene.
PopoutResult evaluatePopout(const PopoutOptions& options,
                            const std::function<void(const std::string&, int, int)>& progress = {});
// `smart eval merge` of popout parts (files, as partFiles gives them): their scenes into what one
// process over the whole work writes (popout.json, popout.md, Fig. 14 from part 0).
PopoutResult mergePopoutParts(const std::vector<std::filesystem::path>& parts,
                              const std::filesystem::path& out_dir);

}  // namespace smart
