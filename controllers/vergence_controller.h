// VergenceController: the closed loop of paper sections 2.4 and 3 on any HeadBackend. Per frame:
// saliency of each eye (+ top-down), landmark selection and verification, vergence of both eyes
// onto it, depth by triangulation, IOR in head coordinates, and on to the next landmark.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "head/head_backend.h"
#include "head/head_kinematics.h"
#include "saliency/saliency_map_builder.h"
#include "saliency/scan_path.h"
#include "stereo/landmark_selector.h"
#include "stereo/landmark_tracker.h"
#include "stereo/object_centre.h"

namespace smart {

struct VergenceParams {
  double control_period_s = 0.02;    // one control frame: grab, compute, command (50 Hz)
  int max_frames_per_fixation = 40;  // a landmark not converged by then is given up
  // Converged when both eyes hold the landmark within this of their optical axis (horizontal)
  // and the master within converged_vertical_deg vertically, and the eyes have slowed down.
  double converged_deg = 0.03;
  double converged_vertical_deg = 0.25;
  double settled_velocity_rad_s = 0.05;
  // The renderer has no anti-aliasing, so the landmark's measured position moves in whole-pixel
  // steps on some objects and an eye on it hunts: its error jumps across zero by a pixel every
  // frame or two. An eye whose error stayed under one pixel on the last hunting_frames frames,
  // on both sides of zero, is on its landmark as far as the image can tell: it counts as
  // converged.
  int hunting_frames = 4;
  // A landmark whose eyes are still more than approach_deg off it after approach_frames frames
  // (a tracker trapped by a repetitive texture circles in a limit cycle) is given up early.
  int approach_frames = 15;
  double approach_deg = 1.0;
  // After convergence both eyes' views must agree this well: the final verification.
  double fixate_min_ncc = 0.7;
  // Figure and ground: an object is a bounded region. A fixated point around which no bounded
  // silhouette is found (ObjectCentre::filled) lies on the background (a wall, the floor) or on
  // something larger than the window.
  bool require_silhouette = true;
  // A converged point on the silhouette but farther than rim_share of its radius from its middle
  // sits near the rim: the aim moves onto the middle (see track). Infinity: never.
  double rim_share = 0.6;
  // ...tested too when a landmark farther than this is chosen (metres; infinity: never), around
  // the landmark: one with no bounded silhouette is rejected that frame, not after frames of
  // verging on it. A nearer object is large in the view and often cut by the image's edge until
  // the eyes turn to it: it is tested at fixation only.
  double silhouette_at_choice_beyond_m = 1.0;
  // The neck turns when the eyes' mean pan would exceed this, so the landmark stays near the
  // centre of the field (degrees).
  double neck_recenter_deg = 12.0;
  // IOR in head coordinates: a fixated landmark is masked by a disc of this angular radius
  // (the scan path's IOR radius seen at the camera's focal length) around its head-frame point.
  double rejected_ior_s = 1.0;  // how long a rejected or lost candidate stays masked
  // A converged point inside a fixated region's disc and within this relative depth of it is a
  // return to that region: given up, not a new fixation.
  double return_depth_ratio = 0.08;
  // When this many frames passed without a fixation (since the last one or the last turn), a
  // search frame without a landmark turns the head: the first time back to its home pose (every
  // joint at 0: straight ahead, eyes parallel), then around (stall_pans_deg). With the neck turned
  // towards fixated objects the search drifts to the scene's edge (a wall's end, the void beside
  // it), or the objects left to see are at one eye's border only, outside the other's view, and it
  // stalls on plain floor.
  int stalled_frames = 60;
  // The neck pan (degrees) of each stall since the last fixation, in turn: the first is home,
  // the next ones look to either side, where objects seen by one eye only, or at one eye's
  // border, come into both views.
  std::vector<double> stall_pans_deg = {0, 20, -20, 40, -40};
  // A stall's pose within this of the head's joints (every joint, degrees) is skipped.
  double stall_same_pose_deg = 2.0;
  int search_regions = 8;  // regions taken from each eye's scan path per search frame
  // No landmark is looked for while the neck pans faster than this (rad/s), or while it is
  // still more than search_max_neck_turn_deg from its target (it has just been told to turn and
  // not picked up speed yet), the latter for at most search_max_wait_frames in a row (a neck
  // that cannot reach its target does not stop the search). After a fixation the neck turns to
  // recentre the eyes (neck_recenter_deg), a stall turns it too; a landmark chosen then cannot
  // converge before the neck has stopped, and its convergence time was the neck's settling, not
  // the vergence (docs/STEREO.md, session 13). Infinity for both: search on every frame.
  double search_max_neck_speed_rad_s = 0.3;
  double search_max_neck_turn_deg = 1.0;
  int search_max_wait_frames = 25;
  // Verge on the middle of the object under a verified landmark (its disparity-specific pixels,
  // stereo/object_centre.h) rather than on the salient spot, which sits on edges and corners.
  bool aim_at_object_centre = true;
  double object_window_ior_radii = 0.6;  // half side of the window searched, in IOR radii
  // Once both eyes are within reaim_within_deg of the aimed point, its object's middle is found
  // again (window reaim_window_ior_radii) and the aim moves there.
  bool reaim_near_convergence = true;
  double reaim_within_deg = 1.0;
  double reaim_window_ior_radii = 0.8;
  // ...and a template track moves inside the object there, its template within this fraction
  // of the silhouette's radius (no background in it: LandmarkTracker::reanchorInside).
  bool reanchor_inside = true;
  double reanchor_inside_radius = 0.5;
  LandmarkParams landmark;
  TrackerParams tracker;
};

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
};

class VergenceObserver {
 public:
  virtual ~VergenceObserver() = default;
  virtual void onFixation(const FixationEvent&) {}
  virtual void onRejection(const RejectionEvent&) {}
  virtual void onFrame(const FrameView&) {}
};

struct RunSummary {
  int fixations = 0, rejections = 0, frames = 0, abandoned = 0;
  double wall_s = 0;
  double head_s = 0;  // on the backend's clock, from the first frame to the last
  StageTimes median;  // per control frame
};

class VergenceController {
 public:
  // topdown may be null (bottom-up only); it is not owned. kinematics describe the head the
  // backend drives (MujocoHead::geometry() for the model).
  VergenceController(HeadBackend& head, const HeadKinematics& kinematics,
                     const VergenceParams& params, const SaliencyParams& saliency,
                     RegionModulator* topdown = nullptr);
  ~VergenceController();

  // Runs until `fixations` fixations are made or max_frames control frames have passed.
  RunSummary run(int fixations, int max_frames, VergenceObserver* observer = nullptr);
  // One control frame, the unit run() repeats: for viewers that pace, pause and single-step the
  // loop themselves.
  void step(VergenceObserver* observer = nullptr);
  // Counts and median stage times of every frame so far.
  RunSummary summary() const;
  // Back to searching with a fresh IOR: the landmark and every inhibited place are forgotten
  // (counts and frame numbers go on). The head's pose is the caller's (HeadBackend::placeAt).
  void reset();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace smart
