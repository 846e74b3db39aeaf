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
  if (r.truth) target_object_ = r.truth->object;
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

namespace {

nlohmann::json vec3(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

nlohmann::json objectTruthJson(const std::string& name, const ObjectTruth& t) {
  return {{"object", name},
          {"t", t.t},
          {"centre", vec3(t.centre)},
          {"distance_m", t.distance_m},
          {"horizontal_deg", {t.horizontal_deg[0], t.horizontal_deg[1]}},
          {"vertical_deg", {t.vertical_deg[0], t.vertical_deg[1]}},
          {"pointing_error_deg", {t.pointing_error_deg[0], t.pointing_error_deg[1]}},
          {"vergence_error_deg", t.vergence_error_deg},
          {"azimuth_deg", t.azimuth_deg},
          {"elevation_deg", t.elevation_deg},
          {"gaze_azimuth_deg", t.gaze_azimuth_deg},
          {"gaze_elevation_deg", t.gaze_elevation_deg}};
}

}  // namespace

void RunLog::onPursuit(const PursuitEvent& p) {
  nlohmann::json j = {{"event", kPursuitEventNames[static_cast<int>(p.kind)]},
                      {"t", p.t},
                      {"master", std::string(kEyeNames[static_cast<int>(p.master)])},
                      {"base_point", vec3(p.base_point)},
                      {"velocity_m_s", vec3(p.velocity)}};
  if (p.kind == PursuitEvent::Kind::CatchUp) j["error_deg"] = p.error_deg;
  if (!p.reason.empty()) j["reason"] = p.reason;
  if (truth_ && !target_object_.empty()) j["gt"] = {{"object", target_object_}};
  if (!scene_.empty()) j["scene"] = scene_;
  writeLine(j);
}

void RunLog::onFrame(const FrameView& v) {
  if (!frame_lines_) return;
  nlohmann::json j = {{"event", "frame"},
                      {"frame", v.frame},
                      {"t", v.t},
                      {"state", v.state},
                      {"joints", {v.joints[0], v.joints[1], v.joints[2], v.joints[3]}},
                      {"depth_m", numberOrNull(v.depth_m)}};
  if (v.pursuing) {
    j["target"] = {{"seen", v.target_seen},
                   {"measured", vec3(v.target_measured)},
                   {"predicted", vec3(v.target_predicted)}};
  }
  if (truth_ && !target_object_.empty())
    if (const auto t = truth_->objectTruth(target_object_))
      j["gt"] = objectTruthJson(target_object_, *t);
  writeLine(j);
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
          {"pursuits", s.pursuits},
          {"catch_ups", s.catch_ups},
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
