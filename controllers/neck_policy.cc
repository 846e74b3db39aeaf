#include "controllers/neck_policy.h"

#include <spdlog/spdlog.h>

namespace smart {

NeckPolicy::NeckPolicy(const NeckParams& params, const JointLimits& limits)
    : params_(params), limits_(limits) {}

bool NeckPolicy::searchWaits(const HeadState& state) {
  if (std::abs(state.velocities[0]) > params_.search_max_speed_rad_s) return true;
  const bool far =
      std::abs(pan_target_ - state.angles[0]) * 180 / M_PI > params_.search_max_turn_deg;
  if (!far || pan_target_ == unreached_target_) {
    waited_frames_ = 0;
    return false;
  }
  if (++waited_frames_ <= params_.search_max_wait_frames) return true;
  unreached_target_ = pan_target_;  // not waited for again
  waited_frames_ = 0;
  return false;
}

std::optional<JointVector> NeckPolicy::afterFixation(const HeadState& state) {
  frames_since_fixation_ = 0;
  stalls_ = 0;
  const JointVector& q = state.angles;
  const double version = 0.5 * (q[2] + q[3]);
  if (std::abs(version) <= params_.recenter_deg * M_PI / 180.0) return std::nullopt;
  JointVector target = q;
  target[0] += version;
  target[2] -= version;
  target[3] -= version;
  target = limits_.clamp(target);
  pan_target_ = target[0];
  return target;
}

JointVector NeckPolicy::stallPose(int stall) const {
  const auto& pans = params_.stall_pans_deg;
  JointVector turn = JointVector::Zero();
  turn[0] = (pans.empty() ? 0.0 : pans[stall % pans.size()]) * M_PI / 180;
  return limits_.clamp(turn);
}

std::optional<JointVector> NeckPolicy::afterEmptySearch(const JointVector& q) {
  if (frames_since_fixation_ < params_.stalled_frames) return std::nullopt;
  // A turn to where the head already is would only repeat the search that stalled: the next pose
  // is taken instead (the run starts at home, so its first stall looks aside).
  JointVector turn = stallPose(stalls_);
  if (params_.stall_pans_deg.size() > 1 &&
      (turn - q).cwiseAbs().maxCoeff() < params_.stall_same_pose_deg * M_PI / 180)
    turn = stallPose(++stalls_);
  spdlog::debug("no fixation for {} frames: turning to neck pan {:.0f} deg", frames_since_fixation_,
                turn[0] * 180 / M_PI);
  ++stalls_;
  frames_since_fixation_ = 0;
  pan_target_ = turn[0];
  return turn;
}

void NeckPolicy::reset() {
  frames_since_fixation_ = 0;
  stalls_ = 0;
  waited_frames_ = 0;
  unreached_target_ = NAN;
}

}  // namespace smart
