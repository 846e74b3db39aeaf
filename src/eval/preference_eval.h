// PreferenceEvaluation: `smart eval table2`, the paper's Table 2 (section 4.2.2, Figs. 12-13).
// Scenes each hold one target-class object ("lips") among distractors; the preference memory is
// trained on the training scenes' scan paths (target preferred, everything else refused), then
// the test images whose first salient area is the target are counted, bottom-up only and with
// the top-down memory. JSON, a Markdown table beside the paper's, Figs. 12 and 13.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "attention/preference_memory.h"
#include "camera/camera_model.h"
#include "eval/eval_shard.h"
#include "eval/paper_scenes.h"
#include "head/head_defaults.h"
#include "saliency/scan_path.h"

namespace smart {

struct Table2Options {
  int train = 96, test = 90;
  uint64_t seed = 1;      // training image i: scene seed + i; test image j: seed + train + j
  int objects = 8;        // per scene, the target included
  int train_regions = 8;  // bottom-up scan-path regions the supervisor judges per training image
  int width = kDefaultImageWidth, height = kDefaultImageHeight;
  // icos, not icos-ica: the ICA filters spread the SM, so the target is less often among the
  // judged and the asked regions (81 against 91 of 96 training images on seed 1). With icos the
  // closer memory decides (margin 0; the memory's default 0.15 was chosen for icos-ica). Chosen
  // on the scene sets of seeds 1, 500, 1000, 2000 and checked on 3000, 4000 (docs/RESULTS.md).
  std::string model = "icos";
  // Top-down settings (the project's defaults unless changed): winner-take-all re-choices per
  // attended region (ScanPathParams::max_modulation_retries), candidates asked before each
  // choice (modulation_candidates), the memory's recognition vigilance.
  int modulation_retries = ScanPathParams{}.max_modulation_retries;
  int modulation_candidates = ScanPathParams{}.modulation_candidates;
  double recognition_vigilance = PreferenceGainParams{}.recognition_vigilance;
  double preference_margin = 0.0;
  // The saliency and memory parameters but those above (model, modulation, vigilance, margin).
  SaliencyParams saliency;
  FuzzyArtParams art = kPreferenceArtDefaults;
  PreferenceGainParams gain;
  nlohmann::json config;          // the full configuration, recorded in table2.json
  std::filesystem::path out_dir;  // empty: nothing written
  void validate() const;          // throws SmartError naming the bad option
  CameraModelParams camera;       // the simulated eyes' camera model (ideal: the pinhole)
  std::string calibration;  // non-empty: the images rectified through this file (smart calibrate)
  // A part of the work (`--shard K/N`): every part trains the memory on all training images (it
  // learns image after image, an order no split keeps) and tests the test images it owns; out_dir
  // receives table2-part-K-of-N.json with its Fig. 13 candidate (and Fig. 12 from part 0).
  EvalShard shard;
};

struct HitCount {
  int hits = 0;
  double percent = 0;
};

struct Table2Result {
  int train = 0, test = 0;
  int train_target_in_path = 0;  // training images whose target was among the judged regions
  int train_target_first = 0;    // ... was the first salient area (bottom-up)
  int test_target_visible = 0;   // test images showing the target (targetPixels >= 16)
  int preferred_categories = 0, refused_categories = 0;
  HitCount bottom_up, top_down;
  HitCount top_down_near;  // top-down, a target pixel within kNearTargetPx of the centre
  double wall_s = 0;
  nlohmann::json config;         // Table2Options::config
  nlohmann::json json() const;   // {"train":..,"test":..,"bottom_up":{..},"top_down":{..}}
  std::string markdown() const;  // the table beside the paper's
};

// The simulated trainer: a region on the target class is preferred, any other region (another
// object, floor, wall, sky) refused.
Supervision superviseTarget(const std::string& region_class);

// How many pixels of the left image show a target-class object.
int targetPixels(const RenderedView& view);

// Is the first salient area on the target? Its centre pixel's segmentation class decides.
bool firstAreaOnTarget(const RenderedView& view, const std::vector<AttendedRegion>& regions);

// Is a target pixel within tolerance_px of the first salient area's centre? (The SM's pixel is
// 4 image pixels: its peak locates a region only to that.)
inline constexpr int kNearTargetPx = 4;
bool firstAreaNearTarget(const RenderedView& view, const std::vector<AttendedRegion>& regions,
                         int tolerance_px = kNearTargetPx);

// progress(phase "train"/"test", i, n) after each image.
Table2Result evaluatePreference(
    const Table2Options& options,
    const std::function<void(const std::string&, int, int)>& progress = {});

// `smart eval merge` of table2 parts (files, as partFiles gives them): their test counts summed
// into what one process over the whole work writes (table2.json, table2.md, Figs. 12 and 13).
Table2Result mergeTable2Parts(const std::vector<std::filesystem::path>& parts,
                              const std::filesystem::path& out_dir);

}  // namespace smart
