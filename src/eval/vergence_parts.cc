#include "eval/vergence_parts.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "eval/eval_parts.h"

namespace smart {

// The bars travel as their fields (VergenceBars <-> JSON by name).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(VergenceBars, same_object, card_median_deg, card_p95_deg,
                                   depth_error, pointing_deg, convergence_ms, frames_per_s, camera,
                                   calibrated)

namespace {

nlohmann::json summaryJson(const RunSummary& s) {
  const StageTimes& m = s.median;
  return {{"fixations", s.fixations},
          {"rejections", s.rejections},
          {"frames", s.frames},
          {"abandoned", s.abandoned},
          {"wall_s", exactJson(s.wall_s)},
          {"head_s", exactJson(s.head_s)},
          {"median_ms",
           {exactJson(m.grab_ms), exactJson(m.saliency_ms), exactJson(m.select_ms),
            exactJson(m.track_ms), exactJson(m.command_ms), exactJson(m.total_ms)}}};
}

RunSummary summaryFrom(const nlohmann::json& j) {
  RunSummary s;
  s.fixations = j.at("fixations").get<int>();
  s.rejections = j.at("rejections").get<int>();
  s.frames = j.at("frames").get<int>();
  s.abandoned = j.at("abandoned").get<int>();
  s.wall_s = exactFromJson(j.at("wall_s"));
  s.head_s = exactFromJson(j.at("head_s"));
  const nlohmann::json& m = j.at("median_ms");
  s.median = {exactFromJson(m.at(0)), exactFromJson(m.at(1)), exactFromJson(m.at(2)),
              exactFromJson(m.at(3)), exactFromJson(m.at(4)), exactFromJson(m.at(5))};
  return s;
}

nlohmann::json fixationJson(const ScoredFixation& f) {
  const FixationEvent& e = f.record.event;
  nlohmann::json event = {
      {"index", e.index},
      {"t", exactJson(e.t)},
      {"master", static_cast<int>(e.master)},
      {"frames", e.frames},
      {"convergence_s", exactJson(e.convergence_s)},
      {"joints",
       {exactJson(e.joints[0]), exactJson(e.joints[1]), exactJson(e.joints[2]),
        exactJson(e.joints[3])}},
      {"depth_m", exactJson(e.depth_m)},
      {"fig9_case", e.fig9_case},
      {"base_point",
       {exactJson(e.base_point.x()), exactJson(e.base_point.y()), exactJson(e.base_point.z())}},
      {"ncc", {exactJson(e.ncc[0]), exactJson(e.ncc[1])}},
      {"saliency", exactJson(e.saliency)},
      {"stereo_saliency", exactJson(e.stereo_saliency)},
      {"position",
       {exactJson(e.position[0].x), exactJson(e.position[0].y), exactJson(e.position[1].x),
        exactJson(e.position[1].y)}}};
  nlohmann::json j = {{"scene", f.scene},
                      {"event", event},
                      {"right_object", f.record.right_object},
                      {"same_object", f.same_object},
                      {"monocular", f.monocular},
                      {"kind", f.kind}};
  if (f.record.truth) {
    const FixationTruth& t = *f.record.truth;
    j["truth"] = {{"object", t.object},
                  {"class", t.object_class},
                  {"depth_m", exactJson(t.depth_m)},
                  {"vergence_error_deg", exactJson(t.vergence_error_deg)},
                  {"pointing_error_deg",
                   {exactJson(t.pointing_error_deg[0]), exactJson(t.pointing_error_deg[1])}}};
  }
  return j;
}

ScoredFixation fixationFrom(const nlohmann::json& j) {
  ScoredFixation f;
  f.scene = j.at("scene").get<std::string>();
  const nlohmann::json& e = j.at("event");
  FixationEvent& ev = f.record.event;
  ev.index = e.at("index").get<int>();
  ev.t = exactFromJson(e.at("t"));
  const int master = e.at("master").get<int>();
  if (master != 0 && master != 1) throw SmartError("event.master must be 0 or 1");
  ev.master = static_cast<Eye>(master);
  ev.frames = e.at("frames").get<int>();
  ev.convergence_s = exactFromJson(e.at("convergence_s"));
  for (int i = 0; i < kHeadJointCount; ++i) ev.joints[i] = exactFromJson(e.at("joints").at(i));
  ev.depth_m = exactFromJson(e.at("depth_m"));
  ev.fig9_case = e.at("fig9_case").get<int>();
  for (int i = 0; i < 3; ++i) ev.base_point[i] = exactFromJson(e.at("base_point").at(i));
  for (int i = 0; i < 2; ++i) ev.ncc[i] = exactFromJson(e.at("ncc").at(i));
  ev.saliency = exactFromJson(e.at("saliency"));
  ev.stereo_saliency = exactFromJson(e.at("stereo_saliency"));
  const nlohmann::json& p = e.at("position");
  ev.position[0] = {exactFromJson(p.at(0)), exactFromJson(p.at(1))};
  ev.position[1] = {exactFromJson(p.at(2)), exactFromJson(p.at(3))};
  f.record.right_object = j.at("right_object").get<std::string>();
  f.same_object = j.at("same_object").get<bool>();
  f.monocular = j.at("monocular").get<bool>();
  f.kind = j.at("kind").get<std::string>();
  if (j.contains("truth")) {
    const nlohmann::json& t = j.at("truth");
    FixationTruth truth;
    truth.object = t.at("object").get<std::string>();
    truth.object_class = t.at("class").get<std::string>();
    truth.depth_m = exactFromJson(t.at("depth_m"));
    truth.vergence_error_deg = exactFromJson(t.at("vergence_error_deg"));
    for (int i = 0; i < 2; ++i)
      truth.pointing_error_deg[i] = exactFromJson(t.at("pointing_error_deg").at(i));
    f.record.truth = truth;
  }
  return f;
}

std::vector<VergenceSceneRun> runsFrom(const nlohmann::json& part) {
  part.at("work").at("scenes").get<std::vector<std::string>>();  // well formed, as the bars
  part.at("bars").get<VergenceBars>();
  std::vector<VergenceSceneRun> runs;
  for (const nlohmann::json& r : part.at("runs")) {
    VergenceSceneRun run;
    run.scene = r.at("scene").get<std::string>();
    run.summary = summaryFrom(r.at("summary"));
    for (const nlohmann::json& f : r.at("fixations")) run.fixations.push_back(fixationFrom(f));
    runs.push_back(std::move(run));
  }
  return runs;
}

}  // namespace

nlohmann::json vergencePartJson(const VergenceEvalOptions& o,
                                const std::vector<std::string>& scene_names,
                                const std::vector<VergenceSceneRun>& runs,
                                const VergenceBars& bars) {
  nlohmann::json list = nlohmann::json::array();
  for (const VergenceSceneRun& run : runs) {
    nlohmann::json fixations = nlohmann::json::array();
    for (const ScoredFixation& f : run.fixations) fixations.push_back(fixationJson(f));
    list.push_back(
        {{"scene", run.scene}, {"summary", summaryJson(run.summary)}, {"fixations", fixations}});
  }
  const nlohmann::json work = {{"scenes", scene_names},
                               {"seed", o.seed},
                               {"generated_scenes", o.generated_scenes},
                               {"fixations_per_scene", o.fixations_per_scene},
                               {"max_frames_per_scene", o.max_frames_per_scene},
                               {"model", o.model},
                               {"image", {o.width, o.height}},
                               {"baseline_m", o.baseline_m},
                               {"camera", o.camera.preset},
                               {"calibration", o.calibration},
                               {"serial", !o.serial_port.empty()}};
  nlohmann::json part = partEnvelope("vergence", o.shard, work, o.config);
  part["bars"] = bars;
  part["runs"] = list;
  return part;
}

VergenceEvalResult mergeVergenceParts(const std::vector<std::filesystem::path>& inputs,
                                      const std::filesystem::path& out_dir, bool plots) {
  std::map<std::filesystem::path, std::vector<VergenceSceneRun>> runs_of;
  const std::vector<EvalPart> parts =
      readEvalParts(partFiles(inputs), "vergence", {"bars"},
                    [&](const EvalPart& p) { runs_of[p.file] = runsFrom(p.json); });
  const EvalPart& first = parts.front();
  const std::vector<std::string> names =
      first.json.at("work").at("scenes").get<std::vector<std::string>>();
  std::vector<VergenceSceneRun> runs;
  for (const EvalPart& p : parts) {
    const std::vector<VergenceSceneRun>& own = runs_of.at(p.file);
    const int owned = p.shard.share(static_cast<int>(names.size()));
    if (static_cast<int>(own.size()) != owned)
      throw SmartError(fmt::format("{}: part {} holds {} of its {} scenes", p.file.string(),
                                   p.shard.label(), own.size(), owned));
    for (const VergenceSceneRun& r : own) {
      const auto at = std::find(names.begin(), names.end(), r.scene);
      if (at == names.end() || !p.shard.owns(static_cast<int>(at - names.begin())))
        throw SmartError(fmt::format("{}: scene '{}' is not part {}'s work", p.file.string(),
                                     r.scene, p.shard.label()));
      runs.push_back(r);
    }
  }
  if (!out_dir.empty()) std::filesystem::create_directories(out_dir);
  return finishVergenceEval(names, runs, first.json.at("bars").get<VergenceBars>(),
                            first.json.at("config"), out_dir, plots);
}

}  // namespace smart
