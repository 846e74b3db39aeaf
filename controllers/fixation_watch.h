// FixationWatch: the last still fixation's object, tracked in both eyes wherever it is in the
// images while the search goes on elsewhere, so that one that starts to move (across the view or
// in depth) is seen and pursued. In: each frame's images and joints. Out: whether it moves.
#pragma once

#include <array>
#include <cmath>
#include <opencv2/core.hpp>

#include "controllers/object_aim.h"
#include "controllers/target_filter.h"
#include "controllers/vergence_params.h"
#include "head/head_kinematics.h"
#include "stereo/landmark_tracker.h"

namespace smart {

class FixationWatch {
 public:
  FixationWatch(const FixationWatchParams& params, const TrackerParams& tracker,
                const TargetFilterParams& filter);

  // Watches the object `tracker` follows (aimed at as `aim`, its template cut at depth
  // template_depth_m), fixated at `point` (head-base frame) at time t, until `until`.
  void start(const LandmarkTracker& tracker, const AimedLandmark& aim, const Eigen::Vector3d& point,
             double t, double until, double template_depth_m);
  void stop() { active_ = false; }
  bool active() const { return active_; }

  // One frame's images (exposed at time t, joints q, joint velocities v): the object looked for
  // where its filter puts it, its point measured. Points taken while the gaze turns faster than
  // max_gaze_speed_rad_s (a saccade: smeared images), and frames where it is out of view. The
  // watch ends at its time and when the object is missed max_misses frames in a row where it
  // should be seen. True when the object moves (TargetFilter::moving): the watch is then over.
  bool update(const std::array<cv::Mat, 2>& color, const HeadKinematics& kinematics,
              const PinholeCamera& camera, const JointVector& q, const JointVector& v, double t,
              double max_gaze_speed_rad_s);

  const LandmarkTracker& tracker() const { return tracker_; }
  const AimedLandmark& aim() const { return aim_; }
  const TargetFilter& filter() const { return filter_; }
  // The depth of the last point measured (StereoPoint::depth_m).
  double depthM() const { return depth_m_; }
  double templateDepthM() const { return template_depth_m_; }

 private:
  FixationWatchParams params_;
  LandmarkTracker tracker_;
  AimedLandmark aim_;
  TargetFilter filter_;
  double until_ = 0;
  double depth_m_ = NAN, template_depth_m_ = NAN;
  int misses_ = 0;
  bool active_ = false;
};

}  // namespace smart
