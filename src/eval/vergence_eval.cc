#include "eval/vergence_eval.h"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "backends/backend_factory.h"
#include "controllers/observer_list.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "eval/eval_outputs.h"
#include "eval/eval_parts.h"
#include "eval/gnuplot.h"
#include "eval/paper_scenes.h"
#include "eval/vergence_parts.h"
#include "saliency/saliency_params.h"
#include "sim/scene_generator.h"

namespace smart {
namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(pos));
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

std::string kindOfClass(const std::string& cls) {
  static const std::set<std::string> round = {"ball",      "sphere", "cylinder", "capsule",
                                              "ellipsoid", "fruit",  "mug",      "bottle"};
  if (cls == "card") return "card";
  return round.count(cls) ? "round" : "other";
}

std::string stem(const std::filesystem::path& p) { return p.stem().string(); }

// Ground truth of visibility: is the left eye's object anywhere in the right eye's image?
class VisibilityProbe : public VergenceObserver {
 public:
  explicit VisibilityProbe(GroundTruth& truth) : truth_(truth) {}
  void onFixation(const FixationEvent&) override {
    const std::string object = truth_.objectOnAxis(Eye::Left);
    monocular.push_back(!object.empty() && !truth_.objectInView(Eye::Right, object));
  }
  std::vector<bool> monocular;  // per fixation

 private:
  GroundTruth& truth_;
};

}  // namespace

std::vector<ScoredFixation> runVergenceScene(const std::filesystem::path& scene,
                                             const VergenceEvalOptions& o, RunSummary* summary) {
  // The head: the simulator, or the firmware over a serial link with the scene rendered at the
  // angles it reports; either way the simulator's ground truth at the frame's angles.
  Backend backend = makeBackend(evalBackendOptions(scene.string(), o.width, o.height, o.baseline_m,
                                                   o.camera, o.calibration, o.serial_port, o.baud));
  require(backend.truth != nullptr, "eval: " + scene.string() + " has no simulator behind it");
  HeadBackend& head = *backend.head;
  // A real head keeps its pose from one scene to the next: bring it to the rest pose first, as
  // every simulated scene starts.
  if (!o.serial_port.empty()) head.placeAt(head.limits().clamp(JointVector::Zero()));
  SaliencyParams saliency = o.saliency;
  saliency.model = parseSaliencyModel(o.model);
  VergenceController controller(head, backend.kinematics, o.params, saliency);
  RunLog log({}, backend.truth.get());
  VisibilityProbe probe(*backend.truth);
  ObserverList observers;
  observers.add(&log);
  observers.add(&probe);
  const RunSummary s = controller.run(o.fixations_per_scene, o.max_frames_per_scene, &observers);
  head.stop();
  if (summary) *summary = s;
  std::vector<ScoredFixation> out;
  for (size_t i = 0; i < log.fixations().size(); ++i) {
    const FixationRecord& r = log.fixations()[i];
    ScoredFixation f;
    f.scene = stem(scene);
    f.record = r;
    f.same_object = r.truth && !r.truth->object.empty() && r.truth->object == r.right_object;
    f.monocular = i < probe.monocular.size() && probe.monocular[i];
    f.kind = r.truth ? kindOfClass(r.truth->object_class) : "other";
    out.push_back(f);
  }
  return out;
}

std::string firstFiveShortfall(const std::vector<std::string>& objects) {
  const size_t n = std::min<size_t>(objects.size(), 5);
  for (size_t i = 0; i < n; ++i)
    if (objects[i].empty()) return fmt::format("fixation {} on the background", i + 1);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < i; ++j)
      if (objects[i] == objects[j])
        return fmt::format("fixation {} returns to {}", i + 1, objects[i]);
  if (objects.size() < 5)
    return fmt::format("{} fixation{} in the frame budget", objects.size(),
                       objects.size() == 1 ? "" : "s");
  return "";
}

std::vector<SceneOutcome> sceneOutcomes(const std::vector<std::string>& scene_names,
                                        const std::vector<ScoredFixation>& fixations) {
  std::vector<SceneOutcome> out;
  for (const std::string& name : scene_names) {
    SceneOutcome o;
    o.scene = name;
    for (const ScoredFixation& f : fixations) {
      if (f.scene != name) continue;
      o.objects.push_back(f.record.truth ? f.record.truth->object : "");
      o.same_object.push_back(f.same_object);
    }
    o.first5_shortfall = firstFiveShortfall(o.objects);
    out.push_back(std::move(o));
  }
  return out;
}

VergenceMetrics scoreFixations(const std::vector<ScoredFixation>& all, int scenes) {
  VergenceMetrics m;
  m.scenes = scenes;
  m.fixations = static_cast<int>(all.size());
  std::vector<double> card_verg, card_depth, round_point, conv;
  int same = 0;
  std::map<std::string, std::vector<std::string>> objects_by_scene;
  for (const ScoredFixation& f : all) {
    const FixationRecord& r = f.record;
    same += f.same_object;
    m.monocular_fixations += f.monocular;
    conv.push_back(1000 * r.event.convergence_s);
    objects_by_scene[f.scene].push_back(r.truth ? r.truth->object : "");
    if (!r.truth) continue;
    const FixationTruth& t = *r.truth;
    if (f.kind == "card" && f.same_object) {
      ++m.card_fixations;
      if (std::isfinite(t.vergence_error_deg)) card_verg.push_back(t.vergence_error_deg);
      if (t.depth_m >= 0.4 && t.depth_m <= 2.5) {
        card_depth.push_back(std::abs(r.event.depth_m - t.depth_m) / t.depth_m);
        ++m.depth_fixations;
      }
    }
    if (f.kind == "round" && f.same_object) {
      ++m.round_fixations;
      round_point.push_back(0.5 * (t.pointing_error_deg[0] + t.pointing_error_deg[1]));
    }
  }
  m.verified_same_object = all.empty() ? NAN : double(same) / all.size();
  m.card_vergence_median_deg = quantile(card_verg, 0.5);
  m.card_vergence_p95_deg = quantile(card_verg, 0.95);
  m.card_depth_error_median = quantile(card_depth, 0.5);
  m.round_pointing_median_deg = quantile(round_point, 0.5);
  m.round_pointing_p25_deg = quantile(round_point, 0.25);
  m.round_pointing_p75_deg = quantile(round_point, 0.75);
  m.convergence_median_ms = quantile(conv, 0.5);
  // Every scene counts: one that made fewer than 5 fixations within its frame budget has not
  // shown 5 different objects.
  int scenes_with_5 = 0, distinct5 = 0;
  for (const auto& [scene, objects] : objects_by_scene) {
    scenes_with_5 += objects.size() >= 5;
    distinct5 += firstFiveShortfall(objects).empty();
  }
  m.scenes_short_of_5 = scenes - scenes_with_5;
  m.first5_distinct_share = scenes > 0 ? double(distinct5) / scenes : NAN;
  return m;
}

VergenceEvalResult finishVergenceEval(const std::vector<std::string>& names,
                                      const std::vector<VergenceSceneRun>& runs,
                                      const VergenceBars& bars, const nlohmann::json& config,
                                      const std::filesystem::path& out_dir, bool plots) {
  VergenceEvalResult result;
  std::vector<double> grab, sal, sel, track, cmd, total;
  for (const std::string& name : names)
    for (const VergenceSceneRun& run : runs) {
      if (run.scene != name) continue;
      result.fixations.insert(result.fixations.end(), run.fixations.begin(), run.fixations.end());
      const RunSummary& s = run.summary;
      result.metrics.frames += s.frames;
      result.metrics.rejections += s.rejections;
      result.metrics.wall_s += s.wall_s;
      // Per-scene medians weighted equally: a fair summary of the per-frame cost.
      grab.push_back(s.median.grab_ms);
      sal.push_back(s.median.saliency_ms);
      sel.push_back(s.median.select_ms);
      track.push_back(s.median.track_ms);
      cmd.push_back(s.median.command_ms);
      total.push_back(s.median.total_ms);
    }
  result.config = config;
  result.bars = bars;
  result.scenes = sceneOutcomes(names, result.fixations);
  const VergenceMetrics totals = result.metrics;
  result.metrics = scoreFixations(result.fixations, static_cast<int>(names.size()));
  result.metrics.frames = totals.frames;
  result.metrics.rejections = totals.rejections;
  result.metrics.wall_s = totals.wall_s;
  result.metrics.frames_per_wall_s = totals.wall_s > 0 ? totals.frames / totals.wall_s : 0;
  result.metrics.stage_median = {quantile(grab, 0.5),  quantile(sal, 0.5), quantile(sel, 0.5),
                                 quantile(track, 0.5), quantile(cmd, 0.5), quantile(total, 0.5)};

  if (!out_dir.empty()) {
    writeTextAtomically(out_dir / VergenceOutputs::summary, result.json().dump(2) + "\n");
    writeTextAtomically(out_dir / VergenceOutputs::results, result.markdown());
    if (plots) {
      std::vector<double> verg, est, truth, conv;
      for (const ScoredFixation& f : result.fixations) {
        conv.push_back(1000 * f.record.event.convergence_s);
        if (!f.record.truth || !f.same_object) continue;
        if (f.kind == "card" && std::isfinite(f.record.truth->vergence_error_deg))
          verg.push_back(f.record.truth->vergence_error_deg);
        if (std::isfinite(f.record.truth->depth_m)) {
          est.push_back(f.record.event.depth_m);
          truth.push_back(f.record.truth->depth_m);
        }
      }
      plotHistogram(
          out_dir / VergenceOutputs::error_cards, verg, 30,
          {"Vergence error on cards", "residual disparity at the image centre (deg)", "fixations"},
          0.1);
      plotScatterWithIdentity(out_dir / VergenceOutputs::depth_scatter, truth, est,
                              {"Depth by triangulation", "true depth (m)", "estimated depth (m)"});
      plotHistogram(out_dir / VergenceOutputs::convergence, conv, 25,
                    {"Convergence after a new landmark", "simulated time (ms)", "fixations"}, 200);
    }
  }
  return result;
}

int vergenceWorkSize(const VergenceEvalOptions& o) {
  return (o.include_hand_made ? 4 : 0) + static_cast<int>(o.extra_scenes.size()) +
         o.generated_scenes;
}

VergenceEvalResult evaluateVergence(
    const VergenceEvalOptions& o,
    const std::function<void(int, int, const std::string&, const VergenceMetrics&)>& progress) {
  namespace fs = std::filesystem;
  // A calibration file for other images is refused before anything is written.
  readCalibrationFor(o.calibration, o.width, o.height);
  // The work: every scene in a fixed order; a part runs (and generates) only the ones it owns.
  std::vector<fs::path> scenes;
  if (o.include_hand_made)
    for (const char* name : {"table_top", "occlusion", "near_far", "outdoor"})
      scenes.push_back(projectDataDir() / "scenes" / (std::string(name) + ".xml"));
  scenes.insert(scenes.end(), o.extra_scenes.begin(), o.extra_scenes.end());
  const size_t first_generated = scenes.size();
  fs::path gen_dir =
      o.out_dir.empty() ? fs::temp_directory_path() / "smart-eval-scenes" : o.out_dir / "scenes";
  for (int i = 0; i < o.generated_scenes; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "generated_%03d.xml", i);
    scenes.push_back(gen_dir / name);
  }
  std::vector<std::string> names, own_names;
  for (const fs::path& scene : scenes) names.push_back(stem(scene));
  std::vector<VergenceSceneRun> runs;
  std::vector<ScoredFixation> so_far;  // for the progress line
  const int owned = o.shard.share(static_cast<int>(scenes.size()));
  for (size_t i = 0; i < scenes.size(); ++i) {
    if (!o.shard.owns(static_cast<int>(i))) continue;
    if (i >= first_generated) {
      SceneGeneratorOptions g;
      g.seed = o.seed + (i - first_generated);
      g.objects = 8;
      fs::create_directories(gen_dir);
      g.head_include = headIncludePathFor(scenes[i], headModelFile());
      writeTextAtomically(scenes[i], generateScene(g));
    }
    VergenceSceneRun run;
    run.scene = names[i];
    run.fixations = runVergenceScene(scenes[i], o, &run.summary);
    runs.push_back(std::move(run));
    own_names.push_back(names[i]);
    if (progress) {
      so_far.insert(so_far.end(), runs.back().fixations.begin(), runs.back().fixations.end());
      progress(static_cast<int>(runs.size()), owned, names[i],
               scoreFixations(so_far, static_cast<int>(runs.size())));
    }
  }
  const VergenceBars bars = vergenceBars(o.camera, !o.calibration.empty());
  if (o.shard.whole()) return finishVergenceEval(names, runs, bars, o.config, o.out_dir, o.plots);
  if (!o.out_dir.empty())
    writeTextAtomically(o.out_dir / partFileName("vergence", o.shard),
                        vergencePartJson(o, names, runs, bars).dump() + "\n");
  return finishVergenceEval(own_names, runs, bars, o.config, {}, false);
}

nlohmann::json VergenceEvalResult::json() const {
  const VergenceMetrics& m = metrics;
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json j = {{"scenes", m.scenes},
                      {"fixations", m.fixations},
                      {"rejections", m.rejections},
                      {"frames", m.frames},
                      {"wall_s", m.wall_s},
                      {"frames_per_wall_s", m.frames_per_wall_s},
                      {"verified_same_object", num(m.verified_same_object)},
                      {"monocular_fixations", m.monocular_fixations},
                      {"cards",
                       {{"fixations", m.card_fixations},
                        {"vergence_error_median_deg", num(m.card_vergence_median_deg)},
                        {"vergence_error_p95_deg", num(m.card_vergence_p95_deg)},
                        {"depth_fixations_0.4_to_2.5m", m.depth_fixations},
                        {"depth_error_median", num(m.card_depth_error_median)}}},
                      {"round",
                       {{"fixations", m.round_fixations},
                        {"pointing_error_median_deg", num(m.round_pointing_median_deg)},
                        {"pointing_error_quartiles_deg",
                         {num(m.round_pointing_p25_deg), num(m.round_pointing_p75_deg)}}}},
                      {"convergence_median_ms", num(m.convergence_median_ms)},
                      {"first5_distinct_share", num(m.first5_distinct_share)},
                      {"scenes_short_of_5_fixations", m.scenes_short_of_5},
                      {"ms_per_stage",
                       {{"grab", m.stage_median.grab_ms},
                        {"saliency", m.stage_median.saliency_ms},
                        {"select", m.stage_median.select_ms},
                        {"track", m.stage_median.track_ms},
                        {"command_physics", m.stage_median.command_ms},
                        {"frame", m.stage_median.total_ms}}}};
  nlohmann::json list = nlohmann::json::array();
  for (const ScoredFixation& f : fixations) {
    nlohmann::json e = RunLog::fixationJson(f.record);
    e["scene"] = f.scene;
    e["kind"] = f.kind;
    e["same_object"] = f.same_object;
    e["monocular"] = f.monocular;
    list.push_back(e);
  }
  j["fixation_list"] = list;
  if (!config.is_null()) j["config"] = config;
  j["cameras"] = {{"preset", bars.camera}, {"calibrated", bars.calibrated}};
  nlohmann::json per_scene = nlohmann::json::array();
  for (const SceneOutcome& o : scenes)
    per_scene.push_back({{"scene", o.scene},
                         {"objects", o.objects},
                         {"same_object", o.same_object},
                         {"first5_shortfall", o.first5_shortfall}});
  j["per_scene"] = per_scene;
  return j;
}

VergenceBars vergenceBars(const CameraModelParams& camera, bool calibrated) {
  VergenceBars b;
  b.camera = camera.preset;
  b.calibrated = calibrated;
  if (isIdeal(camera)) return b;
  b.frames_per_s = 45;
  if (camera.latency_frames > 0) b.convergence_ms = 250;
  if (camera.preset == "harsh") {
    b.same_object = 1 - 2 * (1 - b.same_object);
    b.card_median_deg *= 2;
    b.card_p95_deg *= 2;
    b.depth_error *= 2;
    b.pointing_deg *= 2;
    b.convergence_ms *= 2;
  }
  return b;
}

std::string VergenceEvalResult::markdown() const {
  const VergenceMetrics& m = metrics;
  const VergenceBars& b = bars;
  std::ostringstream md;
  auto cell = [](double v, const char* fmt) {
    if (!std::isfinite(v)) return std::string("n/a");
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return std::string(buf);
  };
  auto verdict = [](bool ok) { return ok ? "pass" : "**fail**"; };
  md << "# Vergence evaluation\n\n"
     << m.scenes << " scenes, " << m.fixations << " fixations, " << m.rejections
     << " rejected candidates, " << m.frames << " control frames in " << cell(m.wall_s, "%.1f")
     << " s wall. Cameras: " << b.camera
     << (b.calibrated ? ", seen through a calibration file" : ", no calibration") << ".\n\n"
     << "| measure | measured | bar | verdict |\n|---|---|---|---|\n"
     << "| fixations verified on the same object in both eyes | "
     << cell(100 * m.verified_same_object, "%.1f %%")
     << " | >= " << cell(100 * b.same_object, "%.0f") << " % | "
     << verdict(m.verified_same_object >= b.same_object) << " |\n"
     << "| fixations on an object only one eye sees | " << m.monocular_fixations << " | 0 | "
     << verdict(m.monocular_fixations == 0) << " |\n"
     << "| cards: vergence error median (" << m.card_fixations << " fixations) | "
     << cell(m.card_vergence_median_deg, "%.3f deg") << " | <= " << cell(b.card_median_deg, "%.2g")
     << " deg | " << verdict(m.card_vergence_median_deg <= b.card_median_deg) << " |\n"
     << "| cards: vergence error 95th percentile | " << cell(m.card_vergence_p95_deg, "%.3f deg")
     << " | <= " << cell(b.card_p95_deg, "%.2g") << " deg | "
     << verdict(m.card_vergence_p95_deg <= b.card_p95_deg) << " |\n"
     << "| cards 0.4-2.5 m: depth error median (" << m.depth_fixations << " fixations) | "
     << cell(100 * m.card_depth_error_median, "%.2f %%")
     << " | <= " << cell(100 * b.depth_error, "%.0f") << " % | "
     << verdict(m.card_depth_error_median <= b.depth_error) << " |\n"
     << "| round objects: pointing error median (" << m.round_fixations << " fixations; quartiles "
     << cell(m.round_pointing_p25_deg, "%.2f") << " and " << cell(m.round_pointing_p75_deg, "%.2f")
     << ") | " << cell(m.round_pointing_median_deg, "%.3f deg")
     << " | <= " << cell(b.pointing_deg, "%.2g") << " deg | "
     << verdict(m.round_pointing_median_deg <= b.pointing_deg) << " |\n"
     << "| convergence after a new landmark, median | " << cell(m.convergence_median_ms, "%.0f ms")
     << " | <= " << cell(b.convergence_ms, "%.0f") << " ms | "
     << verdict(m.convergence_median_ms <= b.convergence_ms) << " |\n"
     << "| scenes whose first 5 fixations are on 5 different objects (" << m.scenes_short_of_5
     << (m.scenes_short_of_5 == 1 ? " scene" : " scenes") << " made fewer than 5) | "
     << cell(100 * m.first5_distinct_share, "%.0f %%") << " | all | "
     << verdict(m.first5_distinct_share >= 1.0) << " |\n"
     << "| control frames per wall second (one thread, rendering included) | "
     << cell(m.frames_per_wall_s, "%.1f") << " | >= " << cell(b.frames_per_s, "%.0f") << " | "
     << verdict(m.frames_per_wall_s >= b.frames_per_s) << " |\n\n"
     << "Median ms per control frame and stage (median over scenes): grab "
     << cell(m.stage_median.grab_ms, "%.2f") << ", saliency "
     << cell(m.stage_median.saliency_ms, "%.2f") << " (search frames), select "
     << cell(m.stage_median.select_ms, "%.2f") << ", track "
     << cell(m.stage_median.track_ms, "%.2f") << ", command + physics "
     << cell(m.stage_median.command_ms, "%.2f") << ", whole frame "
     << cell(m.stage_median.total_ms, "%.2f") << ".\n\n"
     << "Plots: `vergence_error_cards.png`, `depth_estimated_vs_true.png`, "
        "`convergence_time.png`.\n";
  if (scenes.empty()) return md.str();
  // Per scene: what was fixated, in order, and why the first-5 row fails there.
  md << "\n## Per scene\n\nThe object under the left eye's axis at each fixation (`-`: wall, floor "
        "or sky; `*`: the right eye's axis is on something else).\n\n"
     << "| scene | fixations | first 5 on 5 objects |\n|---|---|---|\n";
  for (const SceneOutcome& o : scenes) {
    std::string list;
    for (size_t i = 0; i < o.objects.size(); ++i) {
      if (i) list += ", ";
      list += o.objects[i].empty() ? "-" : o.objects[i];
      if (!o.same_object[i]) list += "*";
    }
    md << "| " << o.scene << " | " << (list.empty() ? "none" : list) << " | "
       << (o.first5_shortfall.empty() ? "yes" : "**no**: " + o.first5_shortfall) << " |\n";
  }
  return md.str();
}

}  // namespace smart
