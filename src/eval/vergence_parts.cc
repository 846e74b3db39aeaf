#include "eval/vergence_parts.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/code_identity.h"
#include "core/error.h"
#include "core/file_read.h"

namespace smart {

// The bars travel as their fields (VergenceBars <-> JSON by name).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(VergenceBars, same_object, card_median_deg, card_p95_deg,
                                   depth_error, pointing_deg, convergence_ms, frames_per_s, camera,
                                   calibrated)

namespace {

constexpr const char* kPartKind = "smart eval vergence part";
constexpr int kPartFormat = 1;

// Doubles travel exactly: JSON numbers print in their shortest round-trip form; a value that is
// not finite (a depth nobody measured) as a string.
nlohmann::json exact(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

double exactFrom(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "nan") return NAN;
  if (s == "inf") return INFINITY;
  if (s == "-inf") return -INFINITY;
  throw SmartError("'" + s + "' is not a number");
}

nlohmann::json summaryJson(const RunSummary& s) {
  const StageTimes& m = s.median;
  return {{"fixations", s.fixations},
          {"rejections", s.rejections},
          {"frames", s.frames},
          {"abandoned", s.abandoned},
          {"wall_s", exact(s.wall_s)},
          {"head_s", exact(s.head_s)},
          {"median_ms",
           {exact(m.grab_ms), exact(m.saliency_ms), exact(m.select_ms), exact(m.track_ms),
            exact(m.command_ms), exact(m.total_ms)}}};
}

RunSummary summaryFrom(const nlohmann::json& j) {
  RunSummary s;
  s.fixations = j.at("fixations").get<int>();
  s.rejections = j.at("rejections").get<int>();
  s.frames = j.at("frames").get<int>();
  s.abandoned = j.at("abandoned").get<int>();
  s.wall_s = exactFrom(j.at("wall_s"));
  s.head_s = exactFrom(j.at("head_s"));
  const nlohmann::json& m = j.at("median_ms");
  s.median = {exactFrom(m.at(0)), exactFrom(m.at(1)), exactFrom(m.at(2)),
              exactFrom(m.at(3)), exactFrom(m.at(4)), exactFrom(m.at(5))};
  return s;
}

nlohmann::json fixationJson(const ScoredFixation& f) {
  const FixationEvent& e = f.record.event;
  nlohmann::json event = {
      {"index", e.index},
      {"t", exact(e.t)},
      {"master", static_cast<int>(e.master)},
      {"frames", e.frames},
      {"convergence_s", exact(e.convergence_s)},
      {"joints", {exact(e.joints[0]), exact(e.joints[1]), exact(e.joints[2]), exact(e.joints[3])}},
      {"depth_m", exact(e.depth_m)},
      {"fig9_case", e.fig9_case},
      {"base_point", {exact(e.base_point.x()), exact(e.base_point.y()), exact(e.base_point.z())}},
      {"ncc", {exact(e.ncc[0]), exact(e.ncc[1])}},
      {"saliency", exact(e.saliency)},
      {"stereo_saliency", exact(e.stereo_saliency)},
      {"position",
       {exact(e.position[0].x), exact(e.position[0].y), exact(e.position[1].x),
        exact(e.position[1].y)}}};
  nlohmann::json j = {{"scene", f.scene},
                      {"event", event},
                      {"right_object", f.record.right_object},
                      {"same_object", f.same_object},
                      {"monocular", f.monocular},
                      {"kind", f.kind}};
  if (f.record.truth) {
    const FixationTruth& t = *f.record.truth;
    j["truth"] = {
        {"object", t.object},
        {"class", t.object_class},
        {"depth_m", exact(t.depth_m)},
        {"vergence_error_deg", exact(t.vergence_error_deg)},
        {"pointing_error_deg", {exact(t.pointing_error_deg[0]), exact(t.pointing_error_deg[1])}}};
  }
  return j;
}

ScoredFixation fixationFrom(const nlohmann::json& j) {
  ScoredFixation f;
  f.scene = j.at("scene").get<std::string>();
  const nlohmann::json& e = j.at("event");
  FixationEvent& ev = f.record.event;
  ev.index = e.at("index").get<int>();
  ev.t = exactFrom(e.at("t"));
  const int master = e.at("master").get<int>();
  if (master != 0 && master != 1) throw SmartError("event.master must be 0 or 1");
  ev.master = static_cast<Eye>(master);
  ev.frames = e.at("frames").get<int>();
  ev.convergence_s = exactFrom(e.at("convergence_s"));
  for (int i = 0; i < kHeadJointCount; ++i) ev.joints[i] = exactFrom(e.at("joints").at(i));
  ev.depth_m = exactFrom(e.at("depth_m"));
  ev.fig9_case = e.at("fig9_case").get<int>();
  for (int i = 0; i < 3; ++i) ev.base_point[i] = exactFrom(e.at("base_point").at(i));
  for (int i = 0; i < 2; ++i) ev.ncc[i] = exactFrom(e.at("ncc").at(i));
  ev.saliency = exactFrom(e.at("saliency"));
  ev.stereo_saliency = exactFrom(e.at("stereo_saliency"));
  const nlohmann::json& p = e.at("position");
  ev.position[0] = {exactFrom(p.at(0)), exactFrom(p.at(1))};
  ev.position[1] = {exactFrom(p.at(2)), exactFrom(p.at(3))};
  f.record.right_object = j.at("right_object").get<std::string>();
  f.same_object = j.at("same_object").get<bool>();
  f.monocular = j.at("monocular").get<bool>();
  f.kind = j.at("kind").get<std::string>();
  if (j.contains("truth")) {
    const nlohmann::json& t = j.at("truth");
    FixationTruth truth;
    truth.object = t.at("object").get<std::string>();
    truth.object_class = t.at("class").get<std::string>();
    truth.depth_m = exactFrom(t.at("depth_m"));
    truth.vergence_error_deg = exactFrom(t.at("vergence_error_deg"));
    for (int i = 0; i < 2; ++i)
      truth.pointing_error_deg[i] = exactFrom(t.at("pointing_error_deg").at(i));
    f.record.truth = truth;
  }
  return f;
}

// One part as read: its file, its shard and what it must share with every other part.
struct Part {
  std::filesystem::path file;
  EvalShard shard;
  nlohmann::json common;  // work, config, bars, code
  std::vector<VergenceSceneRun> runs;
};

Part readPart(const std::filesystem::path& file) {
  const std::string bytes = readFileBytes(file, "partial result (smart eval vergence --shard)");
  Part part;
  part.file = file;
  try {
    const nlohmann::json j = nlohmann::json::parse(bytes);
    if (!j.is_object() || j.value("kind", "") != kPartKind)
      throw SmartError(
          fmt::format("not a partial result of smart eval vergence (kind '{}')", kPartKind));
    if (j.at("format").get<int>() != kPartFormat)
      throw SmartError(
          fmt::format("format {} (this code reads format {})", j.at("format").dump(), kPartFormat));
    part.shard.index = j.at("shard").at("index").get<int>();
    part.shard.count = j.at("shard").at("count").get<int>();
    if (part.shard.count < 1 || part.shard.index < 0 || part.shard.index >= part.shard.count)
      throw SmartError("shard " + j.at("shard").dump() + " is not a part K/N with 0 <= K < N");
    part.common = {{"work", j.at("work")},
                   {"config", j.at("config")},
                   {"bars", j.at("bars")},
                   {"code", j.at("code")}};
    j.at("bars").get<VergenceBars>();  // well formed, as the work's scene list
    j.at("work").at("scenes").get<std::vector<std::string>>();
    for (const nlohmann::json& r : j.at("runs")) {
      VergenceSceneRun run;
      run.scene = r.at("scene").get<std::string>();
      run.summary = summaryFrom(r.at("summary"));
      for (const nlohmann::json& f : r.at("fixations")) run.fixations.push_back(fixationFrom(f));
      part.runs.push_back(std::move(run));
    }
  } catch (const nlohmann::json::exception& e) {
    throw SmartError(file.string() + ": malformed partial result: " + e.what());
  } catch (const SmartError& e) {
    throw SmartError(file.string() + ": " + e.what());
  }
  return part;
}

// The first place two JSON values differ, as a JSON pointer ("/work/seed").
std::string firstDifference(const nlohmann::json& a, const nlohmann::json& b) {
  const nlohmann::json patch = nlohmann::json::diff(a, b);
  return patch.empty() ? "" : patch.at(0).at("path").get<std::string>();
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
  return {{"kind", kPartKind},
          {"format", kPartFormat},
          {"shard", {{"index", o.shard.index}, {"count", o.shard.count}}},
          {"work", work},
          {"config", o.config},
          {"bars", bars},
          {"code", codeIdentity()},
          {"runs", list}};
}

VergenceEvalResult mergeVergenceParts(const std::vector<std::filesystem::path>& inputs,
                                      const std::filesystem::path& out_dir, bool plots) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const fs::path& in : inputs) {
    std::error_code ec;
    if (!fs::is_directory(in, ec)) {
      files.push_back(in);
      continue;
    }
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(in)) {
      const std::string name = entry.path().filename().string();
      if (name.starts_with("vergence-part-") && name.ends_with(".json")) found.push_back(entry);
    }
    if (found.empty()) throw SmartError(in.string() + ": no vergence-part-*.json in this folder");
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  require(!files.empty(), "eval merge: no partial results given");
  std::vector<Part> parts;
  for (const fs::path& f : files) parts.push_back(readPart(f));
  const Part& first = parts.front();
  const int n = first.shard.count;
  std::map<int, const Part*> by_index;
  for (const Part& p : parts) {
    if (p.shard.count != n)
      throw SmartError(fmt::format("{}: part {} of another split than {} (part {})",
                                   p.file.string(), p.shard.label(), first.file.string(),
                                   first.shard.label()));
    if (p.common != first.common) {
      const std::string at = firstDifference(first.common, p.common);
      throw SmartError(fmt::format("{}: another {} than {} (first difference at {})",
                                   p.file.string(),
                                   at.starts_with("/code")     ? "build of smart"
                                   : at.starts_with("/config") ? "configuration"
                                                               : "work",
                                   first.file.string(), at));
    }
    const auto [it, added] = by_index.emplace(p.shard.index, &p);
    if (!added)
      throw SmartError(fmt::format("{}: part {} is given twice (also {})", p.file.string(),
                                   p.shard.label(), it->second->file.string()));
  }
  std::vector<std::string> missing;
  for (int k = 0; k < n; ++k)
    if (!by_index.count(k)) missing.push_back(EvalShard{k, n}.label());
  if (!missing.empty())
    throw SmartError(
        fmt::format("eval merge: {} of {} parts missing: {} (rerun them with "
                    "--shard)",
                    missing.size(), n, fmt::join(missing, ", ")));
  const std::vector<std::string> names =
      first.common.at("work").at("scenes").get<std::vector<std::string>>();
  std::vector<VergenceSceneRun> runs;
  for (const Part& p : parts) {
    const int owned = p.shard.share(static_cast<int>(names.size()));
    if (static_cast<int>(p.runs.size()) != owned)
      throw SmartError(fmt::format("{}: part {} holds {} of its {} scenes", p.file.string(),
                                   p.shard.label(), p.runs.size(), owned));
    for (const VergenceSceneRun& r : p.runs) {
      const auto at = std::find(names.begin(), names.end(), r.scene);
      if (at == names.end() || !p.shard.owns(static_cast<int>(at - names.begin())))
        throw SmartError(fmt::format("{}: scene '{}' is not part {}'s work", p.file.string(),
                                     r.scene, p.shard.label()));
      runs.push_back(r);
    }
  }
  if (!out_dir.empty()) fs::create_directories(out_dir);
  return finishVergenceEval(names, runs, first.common.at("bars").get<VergenceBars>(),
                            first.common.at("config"), out_dir, plots);
}

}  // namespace smart
