// RunLog: a VergenceObserver that writes the closed loop's events as JSON Lines (one object per
// fixation or rejection, a summary last) and keeps each fixation with its ground truth
// (GroundTruth), pursuit events and, when asked, a line per frame; rejections and frames are
// written, not kept, so a long run's memory stays flat. The file
// is written as FILE.partial line by line and renamed to FILE when the run ends.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "controllers/vergence_controller.h"
#include "head/ground_truth.h"

namespace smart {

struct FixationRecord {
  FixationEvent event;
  std::optional<FixationTruth> truth;
  std::string right_object;  // object under the right eye's axis (ground truth), for verification
};

class RunLog : public VergenceObserver {
 public:
  // path empty: keep records only. truth (not owned) may be null: no ground truth, the real
  // head. With it, each fixation has its truth and each rejected line the object it was on.
  RunLog(const std::filesystem::path& path, const GroundTruth* truth, std::string scene_label = "");
  ~RunLog() override;

  void onFixation(const FixationEvent& f) override;
  void onRejection(const RejectionEvent& r) override;
  void onLinkOutage(const LinkOutage& o) override;
  void onPursuit(const PursuitEvent& p) override;
  // With frame lines on, one line per control frame ("event":"frame": t, the state, the four
  // joint angles in radians, the pursued target's estimate and, with a simulator, its truth).
  void onFrame(const FrameView& v) override;
  void setFrameLines(bool on) { frame_lines_ = on; }
  // Writes the summary line and renames the log into place.
  void finish(const RunSummary& summary, const nlohmann::json& extra = {});

  const std::vector<FixationRecord>& fixations() const { return fixations_; }
  // Every line is also handed to sink as it is written (the Python module's events), the same
  // JSON the file gets.
  void setLineSink(std::function<void(const nlohmann::json&)> sink) { sink_ = std::move(sink); }
  int linkOutages() const { return outages_; }

  static nlohmann::json fixationJson(const FixationRecord& r);
  static nlohmann::json summaryJson(const RunSummary& s);

 private:
  void writeLine(const nlohmann::json& j);

  std::filesystem::path path_, target_, partial_;  // target_: path_ through its symlinks
  std::ofstream out_;
  const GroundTruth* truth_;
  std::string scene_;
  std::vector<FixationRecord> fixations_;
  int outages_ = 0;
  bool frame_lines_ = false;
  std::string target_object_;  // the last fixation's object (truth): the frame lines' target
  std::function<void(const nlohmann::json&)> sink_;
};

}  // namespace smart
