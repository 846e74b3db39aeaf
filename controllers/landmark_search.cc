#include "controllers/landmark_search.h"

#include <spdlog/spdlog.h>

namespace smart {
namespace {

// At debug level: how strong the eye's motion map's change was and where M peaks.
void logMotionPeak(Eye eye, double change, const SaliencyMaps& maps) {
  if (change <= 0 || !spdlog::should_log(spdlog::level::debug)) return;
  cv::Point at;
  cv::minMaxLoc(maps.motion, nullptr, nullptr, nullptr, &at);
  const cv::Point2d px = maps.mapToImage(cv::Point2d(at));
  spdlog::debug(
      "motion map, {} eye: strongest change {:.3f} above the floors, M peaks at "
      "({:.0f}, {:.0f}) px",
      kEyeNames[static_cast<int>(eye)], change, px.x, px.y);
}

}  // namespace

LandmarkSearch::LandmarkSearch(const SaliencyParams& saliency, const SearchParams& search,
                               const LandmarkParams& landmark, RegionModulator* topdown)
    : saliency_(saliency),
      params_(search),
      topdown_(topdown),
      motion_{MotionConspicuity(saliency.motion), MotionConspicuity(saliency.motion)},
      selector_(landmark) {
  builders_.emplace_back(saliency);
  builders_.emplace_back(saliency);
}

void LandmarkSearch::attend(const std::array<cv::Mat, 2>& color, const HeadIor& ior,
                            const JointVector& q, const PinholeCamera& camera) {
  for (int e = 0; e < 2; ++e) {
    builders_[e].compute(color[e], maps_[e]);
    bool with_motion = false;
    if (saliency_.motion.enabled) {
      logMotionPeak(static_cast<Eye>(e), motion_[e].compute(maps_[e].motion), maps_[e]);
      // M has the SM's size once a frame was observed (empty before: nothing to add).
      with_motion = maps_[e].motion.size() == maps_[e].saliency.size();
      if (with_motion)
        cv::scaleAdd(maps_[e].motion, saliency_.motion.weight, maps_[e].saliency,
                     maps_[e].saliency);
    }
    scans_[e].reset(maps_[e], saliency_.scan_path, topdown_);
    ior.inhibit(scans_[e], static_cast<Eye>(e), q, camera);
    if (with_motion) scans_[e].keepThroughIor(maps_[e].motion, saliency_.motion.weight);
    regions_[e].regions.clear();
    for (int k = 0; k < params_.regions; ++k) {
      auto r = scans_[e].next();
      if (!r) break;
      regions_[e].regions.push_back(*r);
    }
  }
}

void LandmarkSearch::observe(const std::array<cv::Mat, 2>& color, const HeadKinematics& kinematics,
                             const JointVector& q, const PinholeCamera& camera, double time,
                             bool sharp) {
  if (!saliency_.motion.enabled) return;
  for (int e = 0; e < 2; ++e)
    motion_[e].addFrame(color[e], kinematics.baseTcamera(static_cast<Eye>(e), q), camera, time,
                        sharp);
}

void LandmarkSearch::clearMotion() {
  for (MotionConspicuity& m : motion_) m.clear();
}

double LandmarkSearch::iorRadiusPx(const PinholeCamera& camera) const {
  return scans_[0].iorRadius() > 0 ? scans_[0].iorRadius() : camera.height / 6.0;
}

}  // namespace smart
