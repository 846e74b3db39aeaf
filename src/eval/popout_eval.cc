#include "eval/popout_eval.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "eval/eval_outputs.h"
#include "eval/eval_parts.h"
#include "eval/paper_figures.h"
#include "eval/paper_scenes.h"
#include "eval/vergence_eval.h"
#include "saliency/saliency_map_builder.h"
#include "saliency/scan_path_drawing.h"
#include "sim/egl_context.h"

namespace smart {
namespace {

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) { return v[i] < v[j]; });
  std::vector<double> r(v.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * (i + j) + 1;  // mean rank of the tie
    i = j + 1;
  }
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Fixated points drawn on the rest-pose left image: numbered circles joined in order.
cv::Mat drawFixations(const RenderedView& view, const std::vector<ScoredFixation>& fixations) {
  cv::Mat out = view.frame.left.color.clone();
  const Eigen::Isometry3d camera_T_base =
      view.head->cameraPose(Eye::Left).inverse() * view.head->worldTbase();
  const PinholeCamera& cam = view.frame.left.camera;
  cv::Point previous(-1, -1);
  for (size_t k = 0; k < fixations.size(); ++k) {
    const Eigen::Vector3d p = camera_T_base * fixations[k].record.event.base_point;
    if (p.z() <= 0) continue;
    const Eigen::Vector2d px = cam.project(p);
    const cv::Point c(static_cast<int>(std::lround(px.x() - 0.5)),
                      static_cast<int>(std::lround(px.y() - 0.5)));
    if (previous.x >= 0) cv::line(out, previous, c, {255, 255, 255}, 1, cv::LINE_AA);
    cv::circle(out, c, 9, {0, 255, 255}, 2, cv::LINE_AA);
    char label[32];
    std::snprintf(label, sizeof label, "%zu %.2fm", k + 1,
                  fixations[k].record.truth ? fixations[k].record.truth->depth_m : NAN);
    cv::putText(out, label, {c.x + 10, c.y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 255, 255}, 1,
                cv::LINE_AA);
    previous = c;
  }
  return out;
}

// A result of `scenes` scenes with no scene yet: the two conditions named, tau set.
PopoutResult popoutOf(const nlohmann::json& config, int scenes, int master_regions, double tau_m) {
  PopoutResult r;
  r.config = config;
  r.scenes = scenes;
  r.master_regions = master_regions;
  r.with_depth = {kWithDepthTerm, tau_m};
  r.without_depth = {kWithoutDepthTerm, INFINITY};
  return r;
}

// The conditions' figures from the scenes' runs, in scene order (the means summed in that order).
void summarizePopout(PopoutResult& r) {
  for (PopoutCondition* c : {&r.with_depth, &r.without_depth}) {
    std::vector<double> correlations, first_depths;
    c->wall_s = 0;
    for (const PopoutScene& s : r.per_scene) {
      const PopoutSceneRun& run = c == &r.with_depth ? s.with_depth : s.without_depth;
      c->fixations += static_cast<int>(run.fixated.size());
      c->wall_s += run.wall_s;
      if (run.fixated.empty()) continue;
      ++c->scenes_with_fixation;
      const std::string& first = run.fixated.front();
      c->first_on_nearest += !first.empty() && first == s.nearest;
      for (size_t k = 0; k < s.by_depth.size() && k < 2; ++k)
        c->first_on_two_nearest += !first.empty() && first == s.by_depth[k];
      if (std::isfinite(run.first_depth_m)) first_depths.push_back(run.first_depth_m);
      if (std::isfinite(run.rank_correlation)) correlations.push_back(run.rank_correlation);
    }
    c->first_on_nearest_share = r.scenes > 0 ? double(c->first_on_nearest) / r.scenes : 0;
    c->correlated_scenes = static_cast<int>(correlations.size());
    if (!correlations.empty())
      c->rank_correlation_mean =
          std::accumulate(correlations.begin(), correlations.end(), 0.0) / correlations.size();
    c->first_depth_median_m = median(first_depths);
  }
}

nlohmann::json runJson(const PopoutSceneRun& r) {
  return {{"fixated", r.fixated},
          {"first_depth_m", exactJson(r.first_depth_m)},
          {"rank_correlation", exactJson(r.rank_correlation)},
          {"wall_s", exactJson(r.wall_s)}};
}

PopoutSceneRun runFrom(const nlohmann::json& j) {
  return {j.at("fixated").get<std::vector<std::string>>(), exactFromJson(j.at("first_depth_m")),
          exactFromJson(j.at("rank_correlation")), exactFromJson(j.at("wall_s"))};
}

nlohmann::json sceneJson(const PopoutScene& s) {
  return {{"nearest", s.nearest},
          {"by_depth", s.by_depth},
          {kWithDepthTerm, runJson(s.with_depth)},
          {kWithoutDepthTerm, runJson(s.without_depth)}};
}

PopoutScene sceneFrom(const nlohmann::json& j) {
  return {j.at("nearest").get<std::string>(), j.at("by_depth").get<std::vector<std::string>>(),
          runFrom(j.at(kWithDepthTerm)), runFrom(j.at(kWithoutDepthTerm))};
}

// Fig. 14: scene 1 at the rest pose: both eyes, the static and the stereo SM (the depth term
// applied with the rendered depth everywhere, as a picture of what the term does), and the
// fixations of the closed loop with and without the depth term.
void writeFig14(const PopoutOptions& o, const StereoCalibration* calibration,
                const std::filesystem::path& scene, const std::string& nearest,
                const std::map<std::string, std::vector<ScoredFixation>>& fixations) {
  const RenderedView view = renderRestView(scene, o.width, o.height, o.camera, calibration);
  SaliencyParams sp = o.saliency;
  sp.model = parseSaliencyModel(o.model);
  SaliencyMapBuilder builder(sp);
  SaliencyMaps maps;
  builder.compute(view.frame.left.color, maps);
  cv::Mat depth_small, stereo_sm;
  cv::resize(view.frame.left.depth, depth_small, maps.saliency.size(), 0, 0, cv::INTER_AREA);
  cv::exp(depth_small * (-1.0 / o.tau_m), stereo_sm);
  stereo_sm = stereo_sm.mul(maps.saliency);
  const cv::Size size = view.frame.left.color.size();
  char tau[48];
  std::snprintf(tau, sizeof tau, "stereo SM  S*exp(-z/%.1f m)", o.tau_m);
  writeFigure(o.out_dir / PopoutOutputs::fig14,
              "Fig. 14: stereo saliency and vergence (scene seed " + std::to_string(o.seed) +
                  ", nearest: " + (nearest.empty() ? "none" : nearest) + ")",
              {{{view.frame.left.color, "left eye"},
                {view.frame.right.color, "right eye"},
                {mapPanelImage(maps.saliency, size), "static SM (left)"}},
               {{mapPanelImage(stereo_sm, size), tau},
                {drawFixations(view, fixations.at(kWithDepthTerm)), "fixations, with depth term"},
                {drawFixations(view, fixations.at(kWithoutDepthTerm)), "fixations, without"}}},
              size);
}

}  // namespace

void PopoutOptions::validate() const {
  require(scenes >= 1, "popout: --scenes must be at least 1, got " + std::to_string(scenes));
  require(fixations >= 1,
          "popout: --fixations must be at least 1, got " + std::to_string(fixations));
  require(objects >= 1 && objects <= 64, "popout: --objects must be 1..64");
  require(tau_m > 0, "popout: --tau must be positive (metres)");
  require(master_regions >= 1, "popout: --master-regions must be at least 1");
  parseSaliencyModel(model);
}

double spearmanRankCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
  require(a.size() == b.size() && a.size() >= 2,
          "spearmanRankCorrelation: needs two series of the same length >= 2");
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size()), mean = (n + 1) / 2;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += (ra[i] - mean) * (ra[i] - mean);
    sbb += (rb[i] - mean) * (rb[i] - mean);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : NAN;
}

std::vector<std::string> visibleObjectsByDepth(const RenderedView& view, int min_pixels) {
  std::vector<std::pair<double, std::string>> seen;
  for (const SceneObject& o : view.head->objects()) {
    const cv::Mat left = view.frame.left.segmentation == o.id;
    if (cv::countNonZero(left) < min_pixels ||
        cv::countNonZero(view.frame.right.segmentation == o.id) < min_pixels)
      continue;
    std::vector<double> depths;
    for (int y = 0; y < left.rows; ++y)
      for (int x = 0; x < left.cols; ++x)
        if (left.at<uchar>(y, x)) depths.push_back(view.frame.left.depth.at<float>(y, x));
    seen.push_back({median(depths), o.name});
  }
  std::sort(seen.begin(), seen.end());
  std::vector<std::string> names;
  for (const auto& [depth, name] : seen) names.push_back(name);
  return names;
}

std::string nearestVisibleObject(const RenderedView& view, int min_pixels) {
  const auto names = visibleObjectsByDepth(view, min_pixels);
  return names.empty() ? "" : names.front();
}

PopoutResult evaluatePopout(const PopoutOptions& o,
                            const std::function<void(const std::string&, int, int)>& progress) {
  o.validate();
  const auto calibration = readCalibrationFor(o.calibration, o.width, o.height);
  if (!o.out_dir.empty()) requireWritableDir(o.out_dir, "popout");
  sharedEglContext();
  ScratchDir dir("smart-popout");
  PopoutResult result = popoutOf(o.config, o.shard.share(o.scenes), o.master_regions, o.tau_m);
  VergenceEvalOptions vo;
  vo.params = o.params;
  vo.saliency = o.saliency;
  vo.fixations_per_scene = o.fixations;
  vo.max_frames_per_scene = o.max_frames;
  vo.model = o.model;
  vo.width = o.width;
  vo.height = o.height;
  vo.baseline_m = o.baseline_m;
  vo.camera = o.camera;
  vo.calibration = o.calibration;
  vo.params.landmark.master_regions = o.master_regions;
  std::filesystem::path first_scene;                               // scene 0, for Fig. 14
  std::map<std::string, std::vector<ScoredFixation>> first_fixed;  // its fixations
  for (int i = 0; i < o.scenes; ++i) {
    if (!o.shard.owns(i)) continue;
    SceneGeneratorOptions g;
    g.seed = o.seed + i;
    g.objects = o.objects;
    const auto scene = writeGeneratedScene(dir.path(), "scene_" + std::to_string(i) + ".xml", g);
    PopoutScene& s = result.per_scene.emplace_back();
    s.by_depth = visibleObjectsByDepth(
        renderRestView(scene, o.width, o.height, o.camera, calibration ? &*calibration : nullptr));
    s.nearest = s.by_depth.empty() ? "" : s.by_depth.front();
    for (const PopoutCondition* c : {&result.with_depth, &result.without_depth}) {
      const auto start = std::chrono::steady_clock::now();
      vo.params.landmark.tau_m = c->tau_m;
      const auto fixations = runVergenceScene(scene, vo, nullptr);
      if (i == 0) {
        first_scene = scene;
        first_fixed[c->name] = fixations;
      }
      PopoutSceneRun& run = c == &result.with_depth ? s.with_depth : s.without_depth;
      for (const ScoredFixation& f : fixations)
        run.fixated.push_back(f.record.truth ? f.record.truth->object : "");
      if (!fixations.empty() && fixations.front().record.truth)
        run.first_depth_m = fixations.front().record.truth->depth_m;
      std::vector<double> order, depth;
      for (const ScoredFixation& f : fixations)
        if (f.record.truth && std::isfinite(f.record.truth->depth_m)) {
          order.push_back(static_cast<double>(order.size() + 1));
          depth.push_back(f.record.truth->depth_m);
        }
      if (order.size() >= 3) run.rank_correlation = spearmanRankCorrelation(order, depth);
      run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (progress) progress(c->name, static_cast<int>(result.per_scene.size()), result.scenes);
    }
  }
  summarizePopout(result);
  if (o.out_dir.empty()) return result;
  if (o.shard.owns(0))
    writeFig14(o, calibration ? &*calibration : nullptr, first_scene,
               result.per_scene.front().nearest, first_fixed);
  if (o.shard.whole()) {
    writeTextAtomically(o.out_dir / PopoutOutputs::json, result.json().dump(2) + "\n");
    writeTextAtomically(o.out_dir / PopoutOutputs::markdown, result.markdown());
    return result;
  }
  const nlohmann::json work = {{"scenes", o.scenes},           {"seed", o.seed},
                               {"objects", o.objects},         {"fixations", o.fixations},
                               {"max_frames", o.max_frames},   {"model", o.model},
                               {"image", {o.width, o.height}}, {"baseline_m", o.baseline_m},
                               {"camera", o.camera.preset},    {"calibration", o.calibration}};
  nlohmann::json part = partEnvelope("popout", o.shard, work, o.config);
  part["tau_m"] = exactJson(o.tau_m);
  part["master_regions"] = o.master_regions;
  nlohmann::json scenes = nlohmann::json::array();
  for (const PopoutScene& s : result.per_scene) scenes.push_back(sceneJson(s));
  part["per_scene"] = scenes;
  if (o.shard.owns(0)) addPartFigure(part, o.out_dir / PopoutOutputs::fig14);
  writeTextAtomically(o.out_dir / partFileName("popout", o.shard), part.dump() + "\n");
  return result;
}

PopoutResult mergePopoutParts(const std::vector<std::filesystem::path>& files,
                              const std::filesystem::path& out_dir) {
  std::map<std::filesystem::path, std::vector<PopoutScene>> scenes_of;
  const std::vector<EvalPart> parts =
      readEvalParts(files, "popout", {"tau_m", "master_regions"}, [&](const EvalPart& p) {
        auto& scenes = scenes_of[p.file];
        for (const nlohmann::json& s : p.json.at("per_scene")) scenes.push_back(sceneFrom(s));
        const int share = p.shard.share(p.json.at("work").at("scenes").get<int>());
        require(static_cast<int>(scenes.size()) == share,
                fmt::format("part {} holds {} scenes, its share of the work is {}", p.shard.label(),
                            scenes.size(), share));
      });
  const nlohmann::json& first = parts.front().json;
  PopoutResult result =
      popoutOf(first.at("config"), first.at("work").at("scenes").get<int>(),
               first.at("master_regions").get<int>(), exactFromJson(first.at("tau_m")));
  // Scene i is the (i / N)-th of part i % N.
  const int n = parts.front().shard.count;
  for (int i = 0; i < result.scenes; ++i)
    result.per_scene.push_back(scenes_of.at(parts[i % n].file).at(i / n));
  summarizePopout(result);
  std::filesystem::create_directories(out_dir);
  writeFilesAtomically(
      {{out_dir / PopoutOutputs::fig14, partFigure(parts.front(), PopoutOutputs::fig14)},
       {out_dir / PopoutOutputs::json, result.json().dump(2) + "\n"},
       {out_dir / PopoutOutputs::markdown, result.markdown()}});
  return result;
}

nlohmann::json PopoutResult::json() const {
  auto num = [](double v) {
    return std::isfinite(v) ? nlohmann::json(std::round(v * 1000) / 1000) : nlohmann::json();
  };
  auto cond = [&](const PopoutCondition& c) {
    return nlohmann::json{{"tau_m", num(c.tau_m)},
                          {"fixations", c.fixations},
                          {"scenes_with_fixation", c.scenes_with_fixation},
                          {"first_on_nearest", c.first_on_nearest},
                          {"first_on_nearest_share", num(c.first_on_nearest_share)},
                          {"first_on_two_nearest", c.first_on_two_nearest},
                          {"rank_correlation_scenes", c.correlated_scenes},
                          {"rank_correlation_order_depth", num(c.rank_correlation_mean)},
                          {"first_fixation_depth_median_m", num(c.first_depth_median_m)},
                          {"wall_s", num(c.wall_s)}};
  };
  nlohmann::json list = nlohmann::json::array();
  for (const PopoutScene& s : per_scene)
    list.push_back({{"nearest", s.nearest},
                    {"visible_by_depth", s.by_depth},
                    {kWithDepthTerm, s.with_depth.fixated},
                    {kWithoutDepthTerm, s.without_depth.fixated}});
  nlohmann::json j = {{"scenes", scenes},
                      {"master_regions", master_regions},
                      {kWithDepthTerm, cond(with_depth)},
                      {kWithoutDepthTerm, cond(without_depth)},
                      {"per_scene", list}};
  if (!config.is_null()) j["config"] = config;
  return j;
}

std::string PopoutResult::markdown() const {
  auto cell = [](double v, const char* fmt) {
    if (!std::isfinite(v)) return std::string("n/a");
    char b[32];
    std::snprintf(b, sizeof b, fmt, v);
    return std::string(b);
  };
  std::ostringstream md;
  md << "| " << scenes << " scenes | with S*exp(-z/tau), tau " << cell(with_depth.tau_m, "%.1f m")
     << " | without (S only) |\n|---|---:|---:|\n"
     << "| first fixation on the nearest object | " << with_depth.first_on_nearest << " ("
     << cell(100 * with_depth.first_on_nearest_share, "%.0f %%") << ") | "
     << without_depth.first_on_nearest << " ("
     << cell(100 * without_depth.first_on_nearest_share, "%.0f %%") << ") |\n"
     << "| first fixation on the nearest or second-nearest object | "
     << with_depth.first_on_two_nearest << " | " << without_depth.first_on_two_nearest << " |\n"
     << "| Spearman rank correlation, fixation order vs true depth (mean over scenes) | "
     << cell(with_depth.rank_correlation_mean, "%+.2f") << " (" << with_depth.correlated_scenes
     << " scenes) | " << cell(without_depth.rank_correlation_mean, "%+.2f") << " ("
     << without_depth.correlated_scenes << " scenes) |\n"
     << "| true depth of the first fixation, median | "
     << cell(with_depth.first_depth_median_m, "%.2f m") << " | "
     << cell(without_depth.first_depth_median_m, "%.2f m") << " |\n"
     << "| fixations | " << with_depth.fixations << " | " << without_depth.fixations << " |\n"
     << "| wall time | " << cell(with_depth.wall_s, "%.0f s") << " | "
     << cell(without_depth.wall_s, "%.0f s") << " |\n";
  return md.str();
}

}  // namespace smart
