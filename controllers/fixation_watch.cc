#include "controllers/fixation_watch.h"

#include "controllers/head_ior.h"
#include "head/head_joints.h"
#include "stereo/triangulation.h"

namespace smart {

FixationWatch::FixationWatch(const FixationWatchParams& params, const TrackerParams& tracker,
                             const TargetFilterParams& filter)
    : params_(params), tracker_(tracker), filter_(filter) {}

void FixationWatch::start(const LandmarkTracker& tracker, const AimedLandmark& aim,
                          const Eigen::Vector3d& point, double t, double until,
                          double template_depth_m) {
  active_ = params_.watch_s > 0 && until > t;
  if (!active_) return;
  tracker_.copyStateFrom(tracker);
  aim_ = aim;
  filter_.restart(point, t);
  until_ = until;
  misses_ = 0;
  depth_m_ = NAN;
  template_depth_m_ = template_depth_m;
}

bool FixationWatch::update(const std::array<cv::Mat, 2>& color, const HeadKinematics& kinematics,
                           const PinholeCamera& camera, const JointVector& q, const JointVector& v,
                           double t, double max_gaze_speed_rad_s) {
  if (!active_) return false;
  if (t > until_) {
    active_ = false;
    return false;
  }
  if (gazeSpeedRadS(v) > max_gaze_speed_rad_s) return false;
  // Where the features should be: the filter's point at this exposure, less the aim's offset.
  const Eigen::Vector3d expected = filter_.positionAt(t);
  const double margin = params_.margin_px * color[0].cols / 320.0;
  std::array<cv::Point2d, 2> predicted;
  for (int e = 0; e < 2; ++e) {
    const auto px = projectToEye(kinematics, camera, static_cast<Eye>(e), q, expected);
    if (!px || px->x < margin || px->y < margin || px->x > color[e].cols - 1 - margin ||
        px->y > color[e].rows - 1 - margin)
      return false;
    predicted[e] = *px - aim_.offset;
  }
  if (depth_m_ > 0) tracker_.setTemplateScale(template_depth_m_ / depth_m_);
  if (!tracker_.update(color, predicted)) {
    active_ = ++misses_ < params_.max_misses;
    return false;
  }
  misses_ = 0;
  aim_.follow(tracker_);
  const StereoPoint p =
      triangulateLandmark(kinematics, q, camera, toContinuousPixel(aim_.position[0]),
                          toContinuousPixel(aim_.position[1]));
  if (!p.valid) return false;
  filter_.update(p.base_point, t);
  depth_m_ = p.depth_m;
  if (!filter_.moving()) return false;
  active_ = false;
  return true;
}

}  // namespace smart
