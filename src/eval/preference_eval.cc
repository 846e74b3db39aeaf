#include "eval/preference_eval.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>

#include "attention/preference_modulator.h"
#include "attention/scan_path_training.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "eval/eval_outputs.h"
#include "eval/eval_parts.h"
#include "eval/paper_figures.h"
#include "saliency/saliency_map_builder.h"
#include "saliency/scan_path_drawing.h"
#include "sim/egl_context.h"

namespace smart {
namespace {

constexpr int kFigureRegions = 5;

// Paper, Table 2: 96 training images (all with the lips first), 90 test images.
constexpr int kPaperTrain = 96, kPaperTest = 90, kPaperBottomUp = 35, kPaperTopDown = 88;

HitCount hitCount(int hits, int images) { return {hits, images > 0 ? 100.0 * hits / images : 0}; }

// The scan path with each region's supervision marked: P (preferred) green, R (refused) red.
cv::Mat drawSupervisedPath(const cv::Mat& image, const std::vector<SupervisedRegion>& decisions) {
  std::vector<AttendedRegion> regions;
  for (const SupervisedRegion& d : decisions) regions.push_back(d.region);
  cv::Mat out = drawScanPath(image, regions);
  for (const SupervisedRegion& d : decisions) {
    const bool prefer = d.decision == Supervision::Prefer;
    cv::putText(out, prefer ? "P" : "R",
                {static_cast<int>(d.region.x + 6), static_cast<int>(d.region.y + 14)},
                cv::FONT_HERSHEY_SIMPLEX, 0.5,
                prefer ? cv::Scalar(0, 200, 0) : cv::Scalar(0, 0, 230), 2, cv::LINE_AA);
  }
  return out;
}

struct TopDownPath {
  std::vector<AttendedRegion> regions;
  cv::Mat modified;  // the modified SM after the scan path (a copy)
};

TopDownPath topDownPath(const SaliencyMaps& maps, const ScanPathParams& params,
                        RegionModulator& modulator, int count) {
  ScanPath path(maps, params, &modulator);
  TopDownPath out;
  for (int k = 0; k < count; ++k) {
    const auto r = path.next();
    if (!r) break;
    out.regions.push_back(*r);
  }
  out.modified = path.modifiedSaliency().clone();
  return out;
}

// The memory's modulator, logging every region it is asked about with its class (SMART_LOG=debug):
// what the memory recognised and what it got wrong.
class LoggedModulator : public RegionModulator {
 public:
  explicit LoggedModulator(PreferenceModulator& inner) : inner_(inner) {}
  void setView(const RenderedView* view, int image) { view_ = view, image_ = image; }
  double gain(const AttendedRegion& region, const FeaturePatch& patch) override {
    const double g = inner_.gain(region, patch);
    if (view_ != nullptr && spdlog::should_log(spdlog::level::debug)) {
      const PreferenceVerdict& v = inner_.lastVerdict();
      spdlog::debug(
          "table2 test {}: ({:.0f}, {:.0f}) \"{}\" saliency {:.3f} s_p {:.3f} s_r {:.3f} gain "
          "{:.2f}",
          image_, region.x, region.y, leftClassAt(*view_, region.x, region.y), region.saliency,
          v.preferred.resonated() ? v.preferred.match : 0.0,
          v.refused.resonated() ? v.refused.match : 0.0, g);
    }
    return g;
  }

 private:
  PreferenceModulator& inner_;
  const RenderedView* view_ = nullptr;
  int image_ = 0;
};

}  // namespace

void Table2Options::validate() const {
  require(train >= 1, "table2: --train must be at least 1, got " + std::to_string(train));
  require(test >= 1, "table2: --test must be at least 1, got " + std::to_string(test));
  require(objects >= 2 && objects <= 64,
          "table2: --objects must be 2..64 (the target and a distractor), got " +
              std::to_string(objects));
  require(train_regions >= 1, "table2: --train-regions must be at least 1");
  require(modulation_retries >= 0, "table2: --retries must be >= 0");
  require(modulation_candidates >= 0, "table2: --candidates must be >= 0");
  require(recognition_vigilance > 0 && recognition_vigilance <= 1,
          "table2: --recognition-vigilance must be in (0, 1]");
  require(
      preference_margin >= 0 && preference_margin < 1,
      "table2: --preference-margin must be in [0, 1), got " + std::to_string(preference_margin));
  parseSaliencyModel(model);
}

Supervision superviseTarget(const std::string& region_class) {
  return region_class == kTargetClass ? Supervision::Prefer : Supervision::Refuse;
}

int targetPixels(const RenderedView& view) {
  int pixels = 0;
  for (const SceneObject& o : view.head->objects())
    if (o.object_class == kTargetClass)
      pixels += cv::countNonZero(view.frame.left.segmentation == o.id);
  return pixels;
}

bool firstAreaOnTarget(const RenderedView& view, const std::vector<AttendedRegion>& regions) {
  return !regions.empty() &&
         leftClassAt(view, regions.front().x, regions.front().y) == kTargetClass;
}

bool firstAreaNearTarget(const RenderedView& view, const std::vector<AttendedRegion>& regions,
                         int tolerance_px) {
  if (regions.empty()) return false;
  const long cx = std::lround(regions.front().x), cy = std::lround(regions.front().y);
  for (int dy = -tolerance_px; dy <= tolerance_px; ++dy)
    for (int dx = -tolerance_px; dx <= tolerance_px; ++dx)
      if (dx * dx + dy * dy <= tolerance_px * tolerance_px &&
          leftClassAt(view, cx + dx, cy + dy) == kTargetClass)
        return true;
  return false;
}

Table2Result evaluatePreference(const Table2Options& o,
                                const std::function<void(const std::string&, int, int)>& progress) {
  o.validate();
  const auto calibration = readCalibrationFor(o.calibration, o.width, o.height);
  if (!o.out_dir.empty()) requireWritableDir(o.out_dir, "table2");
  const auto start = std::chrono::steady_clock::now();
  sharedEglContext();
  SaliencyParams params = o.saliency;
  params.model = parseSaliencyModel(o.model);
  params.scan_path.max_modulation_retries = o.modulation_retries;
  params.scan_path.modulation_candidates = o.modulation_candidates;
  SaliencyMapBuilder builder(params);
  SaliencyMaps maps;
  PreferenceGainParams gain = o.gain;
  gain.recognition_vigilance = o.recognition_vigilance;
  gain.preference_margin = o.preference_margin;
  PreferenceMemory memory(saliencyFeatureLayout(), o.art, gain);
  ScratchDir scenes("smart-table2");
  auto render = [&](uint64_t seed) {
    SceneGeneratorOptions g;
    g.seed = seed;
    g.objects = o.objects;
    g.one_target = true;
    return renderRestView(writeGeneratedScene(scenes.path(), "scene.xml", g), o.width, o.height,
                          o.camera, calibration ? &*calibration : nullptr);
  };
  Table2Result result;
  result.config = o.config;
  result.train = o.train;
  result.test = o.shard.share(o.test);

  // Training (Fig. 12 (a)): the supervisor judges the bottom-up scan path of each image.
  std::optional<RenderedView> fig12_view;
  std::vector<SupervisedRegion> fig12_decisions;
  for (int i = 0; i < o.train; ++i) {
    RenderedView view = render(o.seed + i);
    builder.compute(view.frame.left.color, maps);
    const auto decisions = trainOnScanPath(
        maps, params.scan_path, o.train_regions,
        [&](const AttendedRegion& r, const FeaturePatch&) {
          return superviseTarget(leftClassAt(view, r.x, r.y));
        },
        memory);
    bool in_path = false;
    for (const SupervisedRegion& d : decisions) in_path |= d.decision == Supervision::Prefer;
    result.train_target_in_path += in_path;
    result.train_target_first +=
        !decisions.empty() && decisions.front().decision == Supervision::Prefer;
    if (i == 0) {
      fig12_decisions = decisions;
      fig12_view = std::move(view);
    }
    if (progress) progress("train", i + 1, o.train);
  }
  result.preferred_categories = memory.preferred().categoryCount();
  result.refused_categories = memory.refused().categoryCount();

  // Test: first salient area, bottom-up and with the memory's modulator.
  PreferenceModulator modulator(memory);
  LoggedModulator logged(modulator);
  std::optional<RenderedView> fig13_view;
  bool fig13_turned = false;
  int fig13_image = -1, tested = 0;
  int bottom_up = 0, top_down = 0, top_down_near = 0;
  // A target smaller than one SM pixel (4 x 4 image pixels) cannot be attended.
  constexpr int kVisibleTargetPixels = 16;
  for (int j = 0; j < o.test; ++j) {
    if (!o.shard.owns(j)) continue;
    RenderedView view = render(o.seed + o.train + j);
    const int target_pixels = targetPixels(view);
    result.test_target_visible += target_pixels >= kVisibleTargetPixels;
    if (target_pixels < kVisibleTargetPixels)
      spdlog::debug("table2 test {} (scene seed {}): the target shows {} pixels", j,
                    o.seed + o.train + j, target_pixels);
    builder.compute(view.frame.left.color, maps);
    const bool bu = firstAreaOnTarget(view, computeScanPath(maps, 1, params.scan_path));
    logged.setView(&view, j);
    const auto td_path = computeScanPath(maps, 1, params.scan_path, &logged);
    logged.setView(nullptr, j);
    const bool td = firstAreaOnTarget(view, td_path);
    if (!td_path.empty())
      spdlog::debug("table2 test {}: first area ({:.0f}, {:.0f}) \"{}\"{}", j, td_path[0].x,
                    td_path[0].y, leftClassAt(view, td_path[0].x, td_path[0].y),
                    td ? "" : " (miss)");
    bottom_up += bu;
    top_down += td;
    top_down_near += firstAreaNearTarget(view, td_path);
    // Fig. 13 shows the first test image the memory turns to the target (else the first one).
    // (A part: the first of its own images; the merge takes the first over all parts.)
    if (!fig13_view || (td && !bu && !fig13_turned)) {
      fig13_turned = td && !bu;
      fig13_image = j;
      fig13_view = std::move(view);
    }
    if (progress) progress("test", ++tested, result.test);
  }
  result.bottom_up = hitCount(bottom_up, result.test);
  result.top_down = hitCount(top_down, result.test);
  result.top_down_near = hitCount(top_down_near, result.test);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (o.out_dir.empty()) return result;
  if (o.shard.whole()) {
    writeTextAtomically(o.out_dir / Table2Outputs::json, result.json().dump(2) + "\n");
    writeTextAtomically(o.out_dir / Table2Outputs::markdown, result.markdown());
  }
  const cv::Size size = fig12_view->frame.left.color.size();
  if (o.shard.owns(0)) {
    // Fig. 12: training scene 1 before training (its judged regions) and after all training.
    builder.compute(fig12_view->frame.left.color, maps);
    const TopDownPath after = topDownPath(maps, params.scan_path, modulator, kFigureRegions);
    writeFigure(o.out_dir / Table2Outputs::fig12,
                "Fig. 12: (a) training (P prefer, R refuse), (b) after training",
                {{{drawSupervisedPath(fig12_view->frame.left.color, fig12_decisions),
                   "(a) bottom-up scan path, supervised"},
                  {drawScanPath(fig12_view->frame.left.color, after.regions),
                   "(b) scan path with the trained memory"}},
                 {{mapPanelImage(maps.saliency, size), "static SM"},
                  {mapPanelImage(after.modified, size), "modified SM (preference and refusal)"}}},
                size);
  }
  if (fig13_view) {
    // Fig. 13: the preferred target on a test scene.
    builder.compute(fig13_view->frame.left.color, maps);
    const auto bu_path = computeScanPath(maps, kFigureRegions, params.scan_path);
    const TopDownPath td_path = topDownPath(maps, params.scan_path, modulator, kFigureRegions);
    writeFigure(
        o.out_dir / Table2Outputs::fig13,
        std::string("Fig. 13: \"") + kTargetClass + "\"-preferable attention on a test scene",
        {{{drawScanPath(fig13_view->frame.left.color, bu_path), "(a) without top-down"},
          {drawScanPath(fig13_view->frame.left.color, td_path.regions),
           "(b) with the top-down memory"},
          {mapPanelImage(td_path.modified, size), "(c) SM after the top-down process"}}},
        size);
  }
  if (o.shard.whole()) return result;
  const nlohmann::json work = {{"train", o.train},
                               {"test", o.test},
                               {"seed", o.seed},
                               {"objects", o.objects},
                               {"train_regions", o.train_regions},
                               {"model", o.model},
                               {"image", {o.width, o.height}},
                               {"camera", o.camera.preset},
                               {"calibration", o.calibration}};
  nlohmann::json part = partEnvelope("table2", o.shard, work, o.config);
  part["training"] = {{"target_in_path", result.train_target_in_path},
                      {"target_first", result.train_target_first},
                      {"preferred_categories", result.preferred_categories},
                      {"refused_categories", result.refused_categories}};
  part["counts"] = {{"test", result.test},
                    {"target_visible", result.test_target_visible},
                    {"bottom_up", bottom_up},
                    {"top_down", top_down},
                    {"top_down_near", top_down_near}};
  part["fig13"] = {{"image", fig13_image}, {"turned", fig13_turned}};
  if (o.shard.owns(0)) addPartFigure(part, o.out_dir / Table2Outputs::fig12);
  if (fig13_view) addPartFigure(part, o.out_dir / Table2Outputs::fig13);
  writeTextAtomically(o.out_dir / partFileName("table2", o.shard), part.dump() + "\n");
  return result;
}

Table2Result mergeTable2Parts(const std::vector<std::filesystem::path>& files,
                              const std::filesystem::path& out_dir) {
  // Each part's counts are read once, on their own; summed once the parts are known to be one
  // work's (the training figures are the same in every part: readEvalParts compares them).
  struct PartCounts {
    int target_visible = 0, bottom_up = 0, top_down = 0, top_down_near = 0;
    int fig13_image = 0;
    bool fig13_turned = false;
  };
  std::map<std::filesystem::path, PartCounts> counts_of;
  const std::vector<EvalPart> parts =
      readEvalParts(files, "table2", {"training"}, [&](const EvalPart& p) {
        const nlohmann::json& c = p.json.at("counts");
        const int share = p.shard.share(p.json.at("work").at("test").get<int>());
        require(c.at("test").get<int>() == share,
                "part " + p.shard.label() + " counts " + c.at("test").dump() +
                    " test images, its share of the work is " + std::to_string(share));
        const nlohmann::json& t = p.json.at("training");
        for (const char* key :
             {"target_in_path", "target_first", "preferred_categories", "refused_categories"})
          t.at(key).get<int>();
        counts_of[p.file] = {c.at("target_visible").get<int>(),
                             c.at("bottom_up").get<int>(),
                             c.at("top_down").get<int>(),
                             c.at("top_down_near").get<int>(),
                             p.json.at("fig13").at("image").get<int>(),
                             p.json.at("fig13").at("turned").get<bool>()};
      });
  const nlohmann::json& first = parts.front().json;
  Table2Result result;
  result.config = first.at("config");
  result.train = first.at("work").at("train").get<int>();
  result.test = first.at("work").at("test").get<int>();
  const nlohmann::json& t = first.at("training");
  result.train_target_in_path = t.at("target_in_path").get<int>();
  result.train_target_first = t.at("target_first").get<int>();
  result.preferred_categories = t.at("preferred_categories").get<int>();
  result.refused_categories = t.at("refused_categories").get<int>();
  int bottom_up = 0, top_down = 0, top_down_near = 0;
  // Fig. 13 as one process chooses it: the first test image the memory turns to the target,
  // else test image 0 (part 0's first).
  const EvalPart* fig13 = &parts.front();
  int fig13_turned_image = -1;
  for (const EvalPart& p : parts) {
    const PartCounts& c = counts_of.at(p.file);
    result.test_target_visible += c.target_visible;
    bottom_up += c.bottom_up;
    top_down += c.top_down;
    top_down_near += c.top_down_near;
    if (c.fig13_turned && (fig13_turned_image < 0 || c.fig13_image < fig13_turned_image)) {
      fig13_turned_image = c.fig13_image;
      fig13 = &p;
    }
  }
  result.bottom_up = hitCount(bottom_up, result.test);
  result.top_down = hitCount(top_down, result.test);
  result.top_down_near = hitCount(top_down_near, result.test);
  std::filesystem::create_directories(out_dir);
  writeFilesAtomically(
      {{out_dir / Table2Outputs::fig12, partFigure(parts.front(), Table2Outputs::fig12)},
       {out_dir / Table2Outputs::fig13, partFigure(*fig13, Table2Outputs::fig13)},
       {out_dir / Table2Outputs::json, result.json().dump(2) + "\n"},
       {out_dir / Table2Outputs::markdown, result.markdown()}});
  return result;
}

nlohmann::json Table2Result::json() const {
  auto hits = [](const HitCount& h) {
    return nlohmann::json{{"hits", h.hits}, {"percent", std::round(h.percent * 10) / 10}};
  };
  nlohmann::json j = {
      {"train", train},
      {"test", test},
      {"target_class", kTargetClass},
      {"train_target_in_judged_regions", train_target_in_path},
      {"train_target_first", train_target_first},
      {"test_target_visible", test_target_visible},
      {"categories", {{"preferred", preferred_categories}, {"refused", refused_categories}}},
      {"bottom_up", hits(bottom_up)},
      {"top_down", hits(top_down)},
      {"top_down_target_within_4px", hits(top_down_near)}};
  if (!config.is_null()) j["config"] = config;
  return j;
}

std::string Table2Result::markdown() const {
  auto percent = [](double v) {
    char b[24];
    std::snprintf(b, sizeof b, "%.1f %%", v);
    return std::string(b);
  };
  std::ostringstream md;
  md << "| | ours | paper |\n|---|---:|---:|\n"
     << "| training images (target `" << kTargetClass << "` among "
     << "distractors) | " << train << " | " << kPaperTrain << " |\n"
     << "| training images whose target was among the judged regions | " << train_target_in_path
     << " | " << kPaperTrain << " (lips first in all) |\n"
     << "| test images | " << test << " | " << kPaperTest << " |\n"
     << "| test images showing the target (16 pixels or more) | " << test_target_visible << " | "
     << kPaperTest << " |\n"
     << "| test images with the target in the 1st salient area, bottom-up SM | " << bottom_up.hits
     << " (" << percent(bottom_up.percent) << ") | " << kPaperBottomUp << " ("
     << percent(100.0 * kPaperBottomUp / kPaperTest) << ") |\n"
     << "| ... with the low-level top-down SM | **" << top_down.hits << " ("
     << percent(top_down.percent) << ")** | " << kPaperTopDown << " ("
     << percent(100.0 * kPaperTopDown / kPaperTest) << ") |\n"
     << "| ... top-down, a target pixel within " << kNearTargetPx
     << " px (one SM pixel) of the area's centre | " << top_down_near.hits << " ("
     << percent(top_down_near.percent) << ") | - |\n";
  return md.str();
}

}  // namespace smart
