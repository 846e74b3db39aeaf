// RunLog: a VergenceObserver that writes the closed loop's events as JSON Lines (one object per
// fixation or rejection, a summary last) and keeps each fixation with its simulator ground truth.
// The file is written as FILE.partial line by line and renamed to FILE when the run ends.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "controllers/vergence_controller.h"
#include "sim/ground_truth.h"

namespace smart {

struct FixationRecord {
  FixationEvent event;
  std::optional<FixationTruth> truth;
  std::string right_object;  // object under the right eye's axis (ground truth), for verification
};

using TruthProvider = std::function<std::optional<FixationTruth>()>;
using RightObjectProvider = std::function<std::string()>;
// The object (ground truth) seen at pixel (x, y) of an eye's image; "" for none.
using RegionObjectProvider = std::function<std::string(Eye, double x, double y)>;

// The simulator's ground truth at each fixation, from `world` posed at the frame's joint angles
// (it must outlive the providers): fixationTruth(), and the object under the right eye's axis.
TruthProvider simulatorTruth(const MujocoHead& world);
RightObjectProvider simulatorRightObject(const MujocoHead& world);
// What the master eye saw at a rejected candidate's centre, in images of width x height.
RegionObjectProvider simulatorRegionObject(const MujocoHead& world, int width, int height);

class RunLog : public VergenceObserver {
 public:
  // path empty: keep records only. truth may be empty (no ground truth: the real head).
  RunLog(const std::filesystem::path& path, TruthProvider truth, RightObjectProvider right_object,
         std::string scene_label = "");
  ~RunLog() override;

  void onFixation(const FixationEvent& f) override;
  void onRejection(const RejectionEvent& r) override;
  // With a provider, each rejected line says which object the candidate was on ("gt").
  void setRegionObject(RegionObjectProvider provider) { region_object_ = std::move(provider); }
  // Writes the summary line and renames the log into place.
  void finish(const RunSummary& summary, const nlohmann::json& extra = {});

  const std::vector<FixationRecord>& fixations() const { return fixations_; }
  const std::vector<RejectionEvent>& rejections() const { return rejections_; }

  static nlohmann::json fixationJson(const FixationRecord& r);
  static nlohmann::json summaryJson(const RunSummary& s);

 private:
  void writeLine(const nlohmann::json& j);

  std::filesystem::path path_, partial_;
  std::ofstream out_;
  TruthProvider truth_;
  RightObjectProvider right_object_;
  RegionObjectProvider region_object_;
  std::string scene_;
  std::vector<FixationRecord> fixations_;
  std::vector<RejectionEvent> rejections_;
};

}  // namespace smart
