// The closed loop's parameters, one struct per unit of controllers/ with its defaults; every
// field is a key of the configuration file (`smart config` prints each with a one-line meaning).
#pragma once

#include <cmath>
#include <vector>

#include "controllers/target_filter.h"
#include "stereo/landmark_selector.h"
#include "stereo/landmark_tracker.h"
#include "stereo/object_centre.h"

namespace smart {

// LandmarkSearch: how much of each eye's scan path a search frame looks at.
struct SearchParams {
  int regions = 8;  // attended regions taken from each eye's scan path per search frame
};

// ConvergenceMonitor: when both eyes are on the aimed point, and when to give it up.
struct ConvergenceParams {
  int max_frames = 40;                   // a landmark not converged by then is given up
  double horizontal_deg = 0.03;          // both eyes' horizontal error within this
  double vertical_deg = 0.25;            // the master's vertical error within this
  double settled_velocity_rad_s = 0.05;  // the eyes and the neck pan slower than this
  // An eye whose error stayed under a pixel for this many frames, on both sides of zero, is on
  // its landmark as far as the image can tell (whole-pixel hunting: huntsAcrossZero).
  int hunting_frames = 4;
  // Still more than approach_deg off after approach_frames frames: given up (a tracker trapped
  // by a repetitive texture circles in a limit cycle).
  int approach_frames = 15;
  double approach_deg = 1.0;
};

// FixationAcceptance: the tests a converged point passes before it is a fixation.
struct AcceptanceParams {
  double min_ncc = 0.7;            // the final verification: both eyes' views agree this well
  bool require_silhouette = true;  // figure and ground: a bounded silhouette around the point
  // A point on the silhouette farther than this share of its radius from its middle is near the
  // rim: the aim moves onto the middle once. Infinity: never.
  double rim_share = 0.6;
  // A landmark farther than this (m) is tested for a bounded silhouette when it is chosen, not
  // only at fixation (a nearer object is often cut by the image's edge until the eyes turn).
  double silhouette_at_choice_beyond_m = 1.0;
};

// ObjectAim: where on the landmark's object the eyes verge (its middle, not the salient spot).
struct AimParams {
  bool at_object_centre = true;          // verge on the object's middle found at the choice
  double object_window_ior_radii = 0.6;  // half side of the window searched, in IOR radii
  // Once both eyes are within reaim_within_deg (horizontally), the middle is found again (window
  // reaim_window_ior_radii, also the acceptance tests' window) and the aim moves there; not while
  // the gaze's turn smears the images by more than reaim_max_smear_px over the exposure the cameras
  // report (2 rad/s for 10 ms: 7 px here).
  bool reaim_near_convergence = true;
  double reaim_within_deg = 1.0;
  double reaim_max_smear_px = 1.0;
  double reaim_window_ior_radii = 0.8;
  // ...and a template track moves inside the object, its template within this share of the
  // silhouette's radius (LandmarkTracker::reanchorInside).
  bool reanchor_inside = true;
  double reanchor_inside_radius = 0.5;
};

// HeadIor: inhibition of return in head coordinates.
struct IorParams {
  double rejected_s = 1.0;  // how long a rejected or lost candidate stays masked
  // A converged point inside a fixated region's disc and within this relative depth of it is a
  // return to that region: given up, not a new fixation.
  double return_depth_ratio = 0.08;
};

// NeckPolicy: when the neck turns, and when the search waits for it.
struct NeckParams {
  double recenter_deg = 12.0;  // after a fixation the neck takes over an eye turn beyond this
  // After this many frames without a fixation, a search frame without a landmark turns the head
  // to the next of stall_pans_deg (neck pan, eyes parallel, tilt level): home first, then aside.
  int stalled_frames = 60;
  std::vector<double> stall_pans_deg = {0, 20, -20, 40, -40};
  double stall_same_pose_deg = 2.0;  // a stall pose within this of the joints is skipped
  // The search waits while the neck pans faster than this (rad/s), or is still more than
  // search_max_turn_deg from its target, the latter at most search_max_wait_frames in a row.
  // Infinity for both: search on every frame.
  double search_max_speed_rad_s = 0.3;
  double search_max_turn_deg = 1.0;
  int search_max_wait_frames = 25;
};

// FixationWatch (controllers/fixation_watch.h): the last still fixation's object watched.
struct FixationWatchParams {
  // How long after a still fixation its object is watched (s); 0: not at all.
  double watch_s = 3.0;
  // Frames in a row it may be missed where it should be in view before the watch ends.
  int max_misses = 5;
  // The object is looked for only where both eyes see it at least this far (px at 320 wide)
  // inside their images.
  double margin_px = 12;
};

// Pursuit: a fixated target that moves is followed (not in the paper: docs/PURSUIT.md).
struct PursuitParams {
  bool enabled = true;
  TargetFilterParams filter;
  // The last still fixation's object stays tracked while the search goes on: one that starts to
  // move (it may move along the line of sight, too slowly to show over a verge's few frames)
  // is pursued.
  FixationWatchParams watch;
  // Points measured while the gaze turns faster than this (rad/s: a saccade, not a pursuit)
  // restart the motion test: the track of a landmark far off the axes is not sure enough.
  double measure_max_gaze_speed_rad_s = 1.0;
  // After a still landmark's fixation the eyes stay on it for hold_frames frames (its IOR and
  // the neck's recentring wait): a target that moves off the line of sight at a few tenths of a
  // m/s is seen moving only over that long, and is then pursued. 0: the search goes on at once.
  int hold_frames = 0;
  // A moving landmark is acquired once both eyes stay within acquire_deg of it (horizontally,
  // the master vertically too) for acquire_frames frames in a row.
  double acquire_deg = 0.3;
  int acquire_frames = 3;
  // Commands aim at where the target will be this long after the frame's read (the servos' lag
  // and the command's way to the joints), plus the images' own age.
  double lead_s = 0.03;
  // ...the neck tilt, slower than the eyes, this long.
  double tilt_lead_s = 0.06;
  // Every this many frames of pursuit the aim moves onto the object's middle again
  // (ObjectAim::recentre); 0: never.
  int recentre_frames = 0;
  // The neck takes over when the gaze is farther than this from the neck's direction.
  double neck_share_deg = 15;
  // A master error beyond this starts a catch-up saccade (counted; the command goes there).
  double catch_up_deg = 1.0;
  // Lost for longer than this: the pursuit ends and the search starts again.
  double lost_after_s = 0.5;
  // Still for this long: the target stopped; the pursuit ends as a fixation and the search goes
  // on.
  double still_after_s = 0.5;
};

struct VergenceParams {
  double control_period_s = 0.02;  // one control frame: grab, compute, command (50 Hz)
  SearchParams search;
  ConvergenceParams convergence;
  AcceptanceParams acceptance;
  AimParams aim;
  IorParams ior;
  NeckParams neck;
  LandmarkParams landmark;
  TrackerParams tracker;
  ObjectCentreParams object_centre;
  PursuitParams pursuit;
};

// Throws SmartError naming the first field out of range.
void validate(const VergenceParams& params);

}  // namespace smart
