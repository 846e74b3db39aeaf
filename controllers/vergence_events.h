// What the closed loop tells the world: a fixation, a rejected candidate, each control frame's
// view (for recordings and viewers), the run's summary and its time per stage.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <string>

#include "head/head_backend.h"
#include "head/head_joints.h"
#include "head/stereo_frame.h"
#include "saliency/saliency_maps.h"
#include "saliency/scan_path.h"
#include "stereo/landmark_selector.h"

namespace smart {

struct StageTimes {
  double grab_ms = 0, saliency_ms = 0, select_ms = 0, track_ms = 0, command_ms = 0, total_ms = 0;
};

struct FixationEvent {
  int index = 0;
  double t = 0;  // backend clock at the depth estimate
  Eye master = Eye::Left;
  int frames = 0;                            // control frames from selection to convergence
  double convergence_s = 0;                  // backend time from selection to convergence
  JointVector joints = JointVector::Zero();  // at the depth estimate
  double depth_m = 0;
  int fig9_case = 0;
  Eigen::Vector3d base_point = Eigen::Vector3d::Zero();
  double ncc[2] = {0, 0};  // final verification per eye
  double saliency = 0, stereo_saliency = 0;
  cv::Point2d position[2];  // landmark in each image at the estimate (pixel centres at integers)
};

struct RejectionEvent {
  double t = 0;
  Eye master = Eye::Left;
  AttendedRegion region;
  std::string reason;
  double best_ncc = -1;
};

// Pursuit of a moving target (docs/PURSUIT.md): started when a moving landmark is acquired, a
// catch-up saccade, the target lost or found again, and the end.
struct PursuitEvent {
  enum class Kind { Start, CatchUp, Lost, Reacquired, End };
  Kind kind = Kind::Start;
  double t = 0;
  Eye master = Eye::Left;
  cv::Point2d position;  // where the target is aimed at in the master's image (px)
  Eigen::Vector3d base_point = Eigen::Vector3d::Zero();  // the target's estimate, head base
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();    // m/s, head base
  double error_deg = 0;                                  // the master's error (catch-up)
  std::string reason;                                    // End: why
};
inline constexpr const char* kPursuitEventNames[] = {"pursuit_start", "catch_up", "target_lost",
                                                     "target_reacquired", "pursuit_end"};

// What one control frame saw and did, for recording and viewers.
struct FrameView {
  int frame = 0;
  double t = 0;
  const StereoFrame* images = nullptr;
  // Null on frames without a search (tracking, or waiting for the neck).
  const std::array<SaliencyMaps, 2>* maps = nullptr;
  const std::array<EyeRegions, 2>* regions = nullptr;
  bool tracking = false;
  cv::Point2d landmark[2];  // current landmark estimate per eye (when tracking)
  Eye master = Eye::Left;
  double depth_m = NAN;  // latest estimate
  StageTimes times;
  // The loop's state ("search", "wait", "verge", "pursue") and the joint angles read this frame.
  const char* state = "search";
  JointVector joints = JointVector::Zero();
  // While pursuing: the target's measured and predicted points (head base; predicted: where the
  // command aims), and whether it was seen this frame.
  bool pursuing = false, target_seen = false;
  Eigen::Vector3d target_measured = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_predicted = Eigen::Vector3d::Zero();
  // Each eye's camera pose in the head base at the angles the images were taken at (camera
  // frame, OpenCV axes -> head base): what viewers project head-base points with.
  std::array<Eigen::Isometry3d, 2> base_T_camera = {Eigen::Isometry3d::Identity(),
                                                    Eigen::Isometry3d::Identity()};
};

class VergenceObserver {
 public:
  virtual ~VergenceObserver() = default;
  virtual void onFixation(const FixationEvent&) {}
  virtual void onRejection(const RejectionEvent&) {}
  virtual void onFrame(const FrameView&) {}
  // The link to the head came back after an outage (HeadBackend::takeLinkOutages).
  virtual void onLinkOutage(const LinkOutage&) {}
  virtual void onPursuit(const PursuitEvent&) {}
};

struct RunSummary {
  int fixations = 0, rejections = 0, frames = 0, abandoned = 0;
  int pursuits = 0, catch_ups = 0;  // pursuits started, catch-up saccades
  double wall_s = 0;
  double head_s = 0;  // on the backend's clock, from the first frame to the last
  StageTimes median;  // per control frame
};

}  // namespace smart
