// ObjectPreferenceEvaluation: `smart eval table1`, the paper's Table 1 (section 4.2.1). For N
// rendered views of generated cluttered scenes and each bottom-up model (ico, icos, icos-ica), how
// many images' k-th salient area (k = 1..5) lands on an object rather than floor, wall or sky, by
// the segmentation ground truth; JSON, a Markdown table beside the paper's and Fig. 11.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "camera/camera_model.h"
#include "eval/eval_shard.h"
#include "head/head_defaults.h"
#include "saliency/scan_path.h"

namespace smart {

inline constexpr int kTable1Ranks = 5;
inline constexpr int kTable1TolerancePx = 4;  // one saliency-map pixel
inline constexpr int kTable1BesidePx = 12;    // a miss this near an object pixel is "beside" one

// Where the salient areas that missed every object landed: the world surface under the centre
// pixel's ray ("sky", "wall", "floor", "pillar", "other": worldSurfaceOf), and how many of them
// had an object pixel within kTable1BesidePx (a peak on an object's rim or just off it);
// pillar_again: misses on a pillar that an earlier area of the same scan path had already
// landed on (a long bar attended once per IOR disc along it).
struct Table1Misses {
  std::map<std::string, int> surface{};
  int beside_object = 0;
  int pillar_again = 0;
  nlohmann::json json() const;
};

struct RenderedView;  // eval/paper_scenes.h

// Adds the areas of `regions` that are not on an object (`on`, regionsOnObjects) to `misses`:
// the world surface under each one's centre pixel, whether an object pixel is within
// kTable1BesidePx of it, and whether it is a pillar an earlier area of `regions` missed on too.
void countTable1Misses(const RenderedView& view, const std::vector<AttendedRegion>& regions,
                       const std::array<bool, kTable1Ranks>& on, Table1Misses& misses);

struct Table1Options {
  int images = 300;
  uint64_t seed = 1;            // image i shows the scene generated with seed + i
  int objects = 8;              // objects per generated scene
  bool busy_background = true;  // SceneGeneratorOptions::busy_background
  int width = kDefaultImageWidth, height = kDefaultImageHeight;
  std::vector<std::string> models = {"ico", "icos", "icos-ica"};
  std::filesystem::path ica_filters;    // icos-ica's filter file; empty: the default
  bool figure_gate = false;             // SaliencyParams::symmetry_figure_gate
  IorShape ior_shape = IorShape::Disc;  // ScanPathParams::ior_shape of every model
  // Every model's saliency parameters but those above (model, filters, gate, IOR shape).
  SaliencyParams saliency;
  nlohmann::json config;          // the full configuration, recorded in the settings
  std::filesystem::path out_dir;  // empty: nothing written
  void validate() const;          // throws SmartError naming the bad option
  CameraModelParams camera;       // the simulated eyes' camera model (ideal: the pinhole)
  std::string calibration;  // non-empty: the images rectified through this file (smart calibrate)
  // A part of the work (`--shard K/N`): only the images it owns; out_dir receives
  // table1-part-K-of-N.json (and Fig. 11 from the part that owns image 0).
  EvalShard shard;
};

struct ModelObjectCounts {
  std::string model;
  std::array<int, kTable1Ranks> per_rank{};  // images whose k-th area is on an object
  int total = 0;
  double percent = 0;  // total / (5 * images)
  // The same with an object pixel within kTable1TolerancePx of the centre (a sensitivity check).
  std::array<int, kTable1Ranks> per_rank_tolerant{};
  int total_tolerant = 0;
  double percent_tolerant = 0;
  Table1Misses misses{};
};

// One conspicuity map alone as the saliency map (a diagnostic: how object-preferable each
// feature is on these scenes), first five areas of its scan path; the maps of the icos-ica model
// (only when it is among the models evaluated).
inline constexpr std::array<const char*, 4> kConspicuityMaps = {"I", "O", "S", "C"};

struct Table1Result {
  int images = 0;
  std::vector<ModelObjectCounts> models;
  std::array<int, kConspicuityMaps.size()> single_map_on_objects{};  // of 5 * images areas
  std::array<Table1Misses, kConspicuityMaps.size()> single_map_misses{};
  bool single_map_done = false;
  // What the run was asked (JSON "settings"): background, ICA filter file, figure gate, IOR
  // shape, so that a table1.json says which variant it is.
  nlohmann::json settings = nlohmann::json::object();
  double wall_s = 0;
  // {"images":N,"settings":{..},"models":{"ico":{"per_rank":..,..},..},
  //  "single_map":{"I":{"total","percent"},..}}
  nlohmann::json json() const;
  std::string markdown() const;  // the table beside the paper's, then where the misses landed
};

// The rule of "lands on an object": the segmentation id (CV_16UC1, 0 = floor, wall, sky, head) at
// the region's centre pixel (its sub-pixel SM peak rounded) is an object's. With tolerance_px > 0:
// an object pixel within that distance of the centre pixel is enough (the SM is at 1/4 scale, so
// a peak is only known to about 4 px). One entry per rank 1..5; ranks the scan path did not reach
// count as not on an object.
std::array<bool, kTable1Ranks> regionsOnObjects(const cv::Mat& segmentation,
                                                const std::vector<AttendedRegion>& regions,
                                                int tolerance_px = 0);

// progress(i, n) after each image. With a shard that is not the whole work the result counts the
// part's own images.
Table1Result evaluateObjectPreference(const Table1Options& options,
                                      const std::function<void(int, int)>& progress = {});
// `smart eval merge` of table1 parts (files, as partFiles gives them): their counts summed into
// what one process over the whole work writes (table1.json, table1.md, Fig. 11 from part 0).
Table1Result mergeTable1Parts(const std::vector<std::filesystem::path>& parts,
                              const std::filesystem::path& out_dir);

}  // namespace smart
