#include "eval/run_log.h"

#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"

namespace smart {
namespace {

nlohmann::json numberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace

RunLog::RunLog(const std::filesystem::path& path, const GroundTruth* truth, std::string scene_label)
    : path_(path), truth_(truth), scene_(std::move(scene_label)) {
  if (path_.empty()) return;
  // A log path that can never be written (a folder, a device) fails now, not after the run.
  checkOutputFile(path_, "log");
  target_ = outputTarget(path_);
  std::error_code ec;
  if (target_.has_parent_path()) std::filesystem::create_directories(target_.parent_path(), ec);
  partial_ = target_;
  partial_ += ".partial";
  out_.open(partial_, std::ios::trunc);
  require(out_.good(), "cannot write log " + partial_.string());
}

RunLog::~RunLog() = default;

void RunLog::writeLine(const nlohmann::json& j) {
  if (sink_) sink_(j);
  if (!out_.is_open()) return;
  out_ << j.dump() << '\n';
  out_.flush();
}

nlohmann::json RunLog::fixationJson(const FixationRecord& r) {
  const FixationEvent& f = r.event;
  nlohmann::json joints;
  for (int i = 0; i < kHeadJointCount; ++i) joints[std::string(kHeadJointNames[i])] = f.joints[i];
  nlohmann::json j = {{"event", "fixation"},
                      {"index", f.index},
                      {"t", f.t},
                      {"master", std::string(kEyeNames[static_cast<int>(f.master)])},
                      {"frames", f.frames},
                      {"convergence_s", f.convergence_s},
                      {"joints", joints},
                      {"depth_m", f.depth_m},
                      {"fig9_case", f.fig9_case},
                      {"ncc", {f.ncc[0], f.ncc[1]}},
                      {"saliency", f.saliency},
                      {"stereo_saliency", f.stereo_saliency}};
  if (r.truth) {
    const FixationTruth& t = *r.truth;
    j["gt"] = {{"object", t.object},
               {"class", t.object_class},
               {"right_object", r.right_object},
               {"depth_m", numberOrNull(t.depth_m)},
               {"vergence_error_deg", numberOrNull(t.vergence_error_deg)},
               {"pointing_error_deg",
                {numberOrNull(t.pointing_error_deg[0]), numberOrNull(t.pointing_error_deg[1])}}};
  }
  return j;
}

void RunLog::onFixation(const FixationEvent& f) {
  FixationRecord r{f, std::nullopt, ""};
  if (truth_) {
    r.truth = truth_->fixation();
    r.right_object = truth_->objectOnAxis(Eye::Right);
  }
  fixations_.push_back(r);
  nlohmann::json j = fixationJson(r);
  if (!scene_.empty()) j["scene"] = scene_;
  writeLine(j);
}

void RunLog::onLinkOutage(const LinkOutage& o) {
  ++outages_;
  writeLine({{"event", "link_outage"},
             {"t", o.ended_at_s},
             {"duration_s", o.duration_s},
             {"request", o.request}});
}

void RunLog::onRejection(const RejectionEvent& r) {
  nlohmann::json j = {{"event", "rejected"},
                      {"t", r.t},
                      {"master", std::string(kEyeNames[static_cast<int>(r.master)])},
                      {"x", r.region.x},
                      {"y", r.region.y},
                      {"saliency", r.region.saliency},
                      {"reason", r.reason},
                      {"ncc", numberOrNull(r.best_ncc)}};
  if (truth_) j["gt"] = {{"object", truth_->objectAt(r.master, r.region.x, r.region.y)}};
  if (!scene_.empty()) j["scene"] = scene_;
  writeLine(j);
}

nlohmann::json RunLog::summaryJson(const RunSummary& s) {
  const StageTimes& m = s.median;
  return {{"event", "summary"},
          {"fixations", s.fixations},
          {"frames", s.frames},
          {"rejections", s.rejections},
          {"abandoned", s.abandoned},
          {"wall_s", s.wall_s},
          {"head_s", s.head_s},
          {"frames_per_wall_s", s.wall_s > 0 ? s.frames / s.wall_s : 0.0},
          {"ms_per_stage",
           {{"grab", m.grab_ms},
            {"saliency", m.saliency_ms},
            {"select", m.select_ms},
            {"track", m.track_ms},
            {"command_physics", m.command_ms},
            {"frame", m.total_ms}}}};
}

void RunLog::finish(const RunSummary& summary, const nlohmann::json& extra) {
  nlohmann::json j = summaryJson(summary);
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  writeLine(j);
  if (!out_.is_open()) return;
  out_.close();
  std::error_code ec;
  std::filesystem::rename(partial_, target_, ec);
  require(!ec,
          "cannot rename " + partial_.string() + " to " + path_.string() + ": " + ec.message());
}

}  // namespace smart
