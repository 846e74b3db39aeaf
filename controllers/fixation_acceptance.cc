#include "controllers/fixation_acceptance.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

namespace smart {
namespace {

ObjectCentreParams resolvingEdgeBands(ObjectCentreParams p) {
  p.resolve_edge_bands = true;
  return p;
}

FixationVerdict reject(std::string reason, const ObjectCentre& here = {}) {
  FixationVerdict v;
  v.kind = FixationVerdict::Kind::Reject;
  v.reason = std::move(reason);
  v.here = here;
  return v;
}

}  // namespace

FixationAcceptance::FixationAcceptance(const AcceptanceParams& params, const AimParams& aim,
                                       const ObjectCentreParams& object)
    : params_(params),
      window_ior_radii_(aim.reaim_window_ior_radii),
      silhouette_finder_(resolvingEdgeBands(object)) {}

ObjectCentre FixationAcceptance::silhouetteAround(const std::array<cv::Mat, 2>& color, Eye m,
                                                  const cv::Point2d (&at)[2],
                                                  double ior_radius_px) {
  const int width = color[0].cols, height = color[0].rows;
  return findObjectAround(silhouette_finder_, color, m, at,
                          static_cast<int>(std::lround(window_ior_radii_ * ior_radius_px)),
                          std::max(width, height));
}

bool FixationAcceptance::nearMiddle(const ObjectCentre& c, const AimedLandmark& aim, Eye m) const {
  const cv::Point2d d = c.master - aim.position[static_cast<int>(m)];
  return std::hypot(d.x, d.y) <= params_.rim_share * c.radius_px;
}

bool FixationAcceptance::worthVerging(const std::array<cv::Mat, 2>& color, const StereoLandmark& l,
                                      double ior_radius_px) {
  if (!params_.require_silhouette || !(l.point.depth_m > params_.silhouette_at_choice_beyond_m))
    return true;
  const ObjectCentre c = silhouetteAround(color, l.master, l.position, ior_radius_px);
  return c.valid && c.filled;
}

FixationVerdict FixationAcceptance::judge(const std::array<cv::Mat, 2>& color,
                                          const AimedLandmark& aim, const double (&ncc)[2],
                                          const IorPlace* returned_to, double ior_radius_px) {
  if (std::min(ncc[0], ncc[1]) < params_.min_ncc)
    return reject("the two eyes' views differ after vergence");
  // The axes must meet on the object: when its silhouette is found around the aimed point and
  // the point is not on it, the eyes verge beside the object (on the wall behind, at the
  // object's depth); the aim moves onto the silhouette's middle once, else the landmark is given
  // up. A point on the silhouette but near its rim moves there too: the other eye's axis, a pixel
  // or two off, passes beside a rim onto the background. After that move the slave eye's axis
  // must be near its own silhouette's middle too, else the eyes are on two different outlines.
  const int mi = aim.masterIndex();
  const ObjectCentre here = silhouetteAround(color, aim.master, aim.position, ior_radius_px);
  const bool bounded = here.valid && here.filled;
  if (params_.require_silhouette && !bounded)
    return reject("no bounded object around the fixated point", here);
  const bool beside = bounded && !here.landmark_on_silhouette;
  const bool near_rim =
      bounded && here.landmark_on_silhouette && !nearMiddle(here, aim, aim.master);
  if (beside && aimed_beside_) return reject("the axes pass beside the object", here);
  if ((beside || near_rim) && !aimed_beside_) {
    aimed_beside_ = true;
    rim_moved_ = near_rim;
    FixationVerdict v;
    v.kind = FixationVerdict::Kind::MoveAim;
    v.move = here.master - aim.position[mi];
    v.here = here;
    spdlog::debug("axes {} the object: aim moved by ({:.1f}, {:.1f}) px",
                  near_rim ? "near the rim of" : "beside", v.move.x, v.move.y);
    return v;
  }
  // Inhibition of return holds for where the eyes end up, not only for where the landmark was
  // chosen: a fixation inside a fixated region is a return.
  if (returned_to) {
    FixationVerdict v =
        reject(fmt::format("returns to fixation #{}'s region (inhibition of return)",
                           returned_to->fixation),
               here);
    v.returned = true;
    return v;
  }
  // The same in the slave eye: both axes must meet the object.
  const Eye slave = aim.master == Eye::Left ? Eye::Right : Eye::Left;
  const ObjectCentre there = silhouetteAround(color, slave, aim.position, ior_radius_px);
  if (rim_moved_ && !(there.valid && there.filled && there.landmark_on_silhouette &&
                      nearMiddle(there, aim, slave)))
    return reject("the slave eye's axis is not on the object's middle", here);
  if (there.valid && there.filled && !there.landmark_on_silhouette)
    return reject("the slave eye's axis passes beside the object", here);
  FixationVerdict v;
  v.kind = FixationVerdict::Kind::Accept;
  v.here = here;
  return v;
}

}  // namespace smart
