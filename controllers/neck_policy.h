// NeckPolicy: what the neck does while the eyes search and verge (not in the paper, whose head
// turns only its eyes: docs/STEREO.md). It recentres the eyes after a fixation, makes the search
// wait while the neck turns, and turns the head when the search stalls. In: the head's state per
// frame. Out: the neck pan target every vergence command uses, and joint targets to send.
#pragma once

#include <cmath>
#include <optional>

#include "controllers/vergence_params.h"
#include "head/head_backend.h"
#include "head/joint_limits.h"

namespace smart {

class NeckPolicy {
 public:
  NeckPolicy(const NeckParams& params, const JointLimits& limits);

  // The run's first frame (or the first after reset()): the neck is taken where it is.
  void start(const HeadState& state) { pan_target_ = state.angles[0]; }
  // Where the neck pan is to go; held while the eyes verge on one landmark.
  double panTarget() const { return pan_target_; }
  // A pursuit moves the neck's target with the gaze; the stall count restarts.
  void follow(double pan_target) {
    pan_target_ = pan_target;
    frames_since_fixation_ = 0;
  }
  // Counts a control frame towards a stall.
  void countFrame() { ++frames_since_fixation_; }

  // Whether the search waits this frame for the neck: it pans faster than search_max_speed, or
  // it is still farther than search_max_turn_deg from its target, the latter for at most
  // search_max_wait_frames in a row per target (a neck that cannot reach it does not stop the
  // search). A landmark chosen while the neck turns converges only once it has stopped.
  bool searchWaits(const HeadState& state);

  // After a fixation: when the eyes' mean pan exceeds recenter_deg, the neck takes it over and
  // the eyes counter-rotate; the targets to send (clamped), or none. The stall count restarts.
  std::optional<JointVector> afterFixation(const HeadState& state);

  // A search frame that found no landmark: after stalled_frames frames without a fixation (or
  // since the last turn) the head turns, first home, then to each of stall_pans_deg in turn; a
  // pose within stall_same_pose_deg of the joints is skipped. The targets to send, or none.
  std::optional<JointVector> afterEmptySearch(const JointVector& q);

  // Forgets the stall count and the waits (the pan target is taken afresh by start()).
  void reset();

 private:
  JointVector stallPose(int stall) const;

  NeckParams params_;
  JointLimits limits_;
  double pan_target_ = 0;
  int frames_since_fixation_ = 0;  // or since the last stall turn
  int stalls_ = 0;                 // stall turns since the last fixation
  int waited_frames_ = 0;          // search frames skipped in a row for the neck's turn
  double unreached_target_ = NAN;  // a pan target the search stopped waiting for
};

}  // namespace smart
