#include "controllers/object_aim.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

namespace smart {

void AimedLandmark::follow(const LandmarkTracker& tracker) {
  for (int e = 0; e < 2; ++e) {
    feature[e] = tracker.position(e);
    position[e] = feature[e] + offset;
  }
}

ObjectCentre findObjectAround(ObjectCentreFinder& finder, const std::array<cv::Mat, 2>& color,
                              Eye master, const cv::Point2d (&at)[2], int half_window_px,
                              int fill_half_px) {
  const int mi = static_cast<int>(master), si = 1 - mi;
  return finder.find(color[mi], color[si], at[mi], at[si], half_window_px, fill_half_px);
}

namespace {

int windowPx(double ior_radii, double ior_radius_px) {
  return static_cast<int>(std::lround(ior_radii * ior_radius_px));
}

}  // namespace

ObjectAim::ObjectAim(const AimParams& params, const ObjectCentreParams& object)
    : params_(params), object_centre_(object) {}

cv::Point2d ObjectAim::offsetAtChoice(const std::array<cv::Mat, 2>& color, const StereoLandmark& l,
                                      const LandmarkTracker& tracker, double ior_radius_px) {
  reaimed_ = false;
  if (!params_.at_object_centre || tracker.mode() == LandmarkTracker::Mode::Blob) return {0, 0};
  const int mi = static_cast<int>(l.master);
  const ObjectCentre c = findObjectAround(object_centre_, color, l.master, l.position,
                                          windowPx(params_.object_window_ior_radii, ior_radius_px));
  if (!c.valid) return {0, 0};
  spdlog::debug("aiming at the object's centre, ({:.1f}, {:.1f}) px from the landmark ({} px)",
                c.master.x - l.position[mi].x, c.master.y - l.position[mi].y, c.pixels);
  return c.master - l.position[mi];
}

bool ObjectAim::offsetToMiddle(const std::array<cv::Mat, 2>& color, const AimedLandmark& aim,
                               double ior_radius_px, ObjectCentre& centre, cv::Point2d& offset) {
  centre = findObjectAround(object_centre_, color, aim.master, aim.position,
                            windowPx(params_.reaim_window_ior_radii, ior_radius_px));
  if (!centre.valid) return false;
  offset = centre.master - aim.position[aim.masterIndex()];
  return std::hypot(offset.x, offset.y) < ior_radius_px;
}

bool ObjectAim::reaimNearConvergence(const std::array<cv::Mat, 2>& color,
                                     const ConvergenceReading& error, double smear_px,
                                     double ior_radius_px, LandmarkTracker& tracker,
                                     AimedLandmark& aim) {
  const double within = params_.reaim_within_deg;
  if (!params_.reaim_near_convergence || reaimed_ ||
      !(std::abs(error.horizontal_deg[0]) < within && std::abs(error.horizontal_deg[1]) < within) ||
      !(smear_px <= params_.reaim_max_smear_px))
    return false;
  reaimed_ = true;
  return moveInside(color, ior_radius_px, tracker, aim);
}

bool ObjectAim::moveInside(const std::array<cv::Mat, 2>& color, double ior_radius_px,
                           LandmarkTracker& tracker, AimedLandmark& aim, bool to_blob) {
  ObjectCentre c;
  cv::Point2d d;
  if (!offsetToMiddle(color, aim, ior_radius_px, c, d)) return false;
  const double moved = std::hypot(d.x, d.y);
  // The track moves inside the object when its middle has texture: a template within
  // reanchor_inside_radius of the silhouette's radius holds no background.
  const std::array<cv::Point2d, 2> middle = {aim.position[0] + d, aim.position[1] + d};
  const int inside_half = static_cast<int>(params_.reanchor_inside_radius * c.radius_px);
  if (params_.reanchor_inside &&
      tracker.reanchorInside(color, aim.master, middle, inside_half, to_blob)) {
    spdlog::debug("re-anchored inside the object, template half {} px, moved ({:.1f}, {:.1f}) px",
                  inside_half, d.x, d.y);
    aim.offset = {0, 0};
  } else if (moved > 1.0) {
    spdlog::debug("re-aimed by ({:.1f}, {:.1f}) px onto the object's middle", d.x, d.y);
    aim.offset += d;
  } else {
    return false;
  }
  aim.follow(tracker);
  return true;
}

bool ObjectAim::recentre(const std::array<cv::Mat, 2>& color, double ior_radius_px,
                         const LandmarkTracker& tracker, AimedLandmark& aim) {
  ObjectCentre c;
  cv::Point2d d;
  if (!offsetToMiddle(color, aim, ior_radius_px, c, d) || !(std::hypot(d.x, d.y) > 0.3))
    return false;
  aim.offset += d;
  aim.follow(tracker);
  return true;
}

double ObjectAim::convergedExtentPx(const std::array<cv::Mat, 2>& color, const AimedLandmark& aim,
                                    const ObjectCentre& here, const LandmarkTracker& tracker,
                                    double ior_radius_px) {
  const int mi = aim.masterIndex();
  const ZeroDisparityRegion zdr =
      zero_disparity_.region(color[0], color[1], aim.position[0], aim.position[1]);
  const ObjectCentre object = findObjectAround(object_centre_, color, aim.master, aim.position,
                                               windowPx(1.5, ior_radius_px));
  auto reach = [&](const ObjectCentre& c) {
    return c.valid ? c.radius_px + std::hypot(c.master.x - aim.position[mi].x,
                                              c.master.y - aim.position[mi].y)
                   : 0.0;
  };
  const double object_px = std::max(reach(here), reach(object));
  const double extent =
      std::max(tracker.extentPx(),
               std::min(std::max(zdr.valid ? zdr.radius_px : 0.0, object_px), 1.5 * ior_radius_px));
  spdlog::debug(
      "fixation extent {:.1f} px (zdr {:.1f}, silhouette {:.1f} px, wider window: {} {:.1f} px), "
      "mode {}",
      extent, zdr.radius_px, here.radius_px,
      object.valid ? (object.filled ? "silhouette" : "specific pixels") : "none", object.radius_px,
      tracker.mode() == LandmarkTracker::Mode::Blob ? "blob" : "template");
  return extent;
}

}  // namespace smart
