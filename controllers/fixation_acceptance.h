// FixationAcceptance: the tests a converged point passes before it counts as a fixation. The
// paper's final verification (section 3: both eyes' views of the landmark agree), and beyond it
// (docs/STEREO.md): figure and ground (a bounded silhouette around the point), both axes on the
// object and near its middle, not a return to a fixated region. In: both images, the aimed point,
// the tracker's scores. Out: accept, move the aim once, or reject with the reason.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <string>

#include "controllers/head_ior.h"
#include "controllers/object_aim.h"
#include "controllers/vergence_params.h"
#include "stereo/object_centre.h"

namespace smart {

struct FixationVerdict {
  enum class Kind { Accept, MoveAim, Reject };
  Kind kind = Kind::Reject;
  std::string reason;     // Reject
  bool returned = false;  // Reject: a return to a fixated region (inhibition of return)
  cv::Point2d move;       // MoveAim: add to the aim's offset
  ObjectCentre here;      // the silhouette around the master's aimed point
};

class FixationAcceptance {
 public:
  FixationAcceptance(const AcceptanceParams& params, const AimParams& aim,
                     const ObjectCentreParams& object);

  // A new landmark: the aim may move once again.
  void restart() { aimed_beside_ = rim_moved_ = false; }

  // Figure and ground when landmark l is chosen farther than silhouette_at_choice_beyond_m: false
  // when no bounded silhouette is around it (a floor's checkers, a wall's edge), which is not
  // worth the frames of verging on it. True otherwise.
  bool worthVerging(const std::array<cv::Mat, 2>& color, const StereoLandmark& l,
                    double ior_radius_px);

  // The verdict on a converged point. `returned_to` is the fixated region the point lies in (or
  // null: HeadIor::fixatedRegionAt); ncc the tracker's per-eye scores. In order: the views agree
  // (min_ncc); a bounded silhouette is there (require_silhouette); the axes are not beside it or
  // near its rim, else the aim moves onto its middle once; no return; the slave's axis is on the
  // object too (and near its middle after a rim move).
  FixationVerdict judge(const std::array<cv::Mat, 2>& color, const AimedLandmark& aim,
                        const double (&ncc)[2], const IorPlace* returned_to, double ior_radius_px);

 private:
  // The silhouette around `at` seen from eye m, in the re-aim window, grown in the whole image
  // (a near object is large).
  ObjectCentre silhouetteAround(const std::array<cv::Mat, 2>& color, Eye m,
                                const cv::Point2d (&at)[2], double ior_radius_px);
  bool nearMiddle(const ObjectCentre& c, const AimedLandmark& aim, Eye m) const;

  AcceptanceParams params_;
  double window_ior_radii_;
  // An edge's blurred band is not a silhouette here (the object, if any, is on one side of it).
  ObjectCentreFinder silhouette_finder_;
  bool aimed_beside_ = false;  // converged beside the object once; the aim moved
  bool rim_moved_ = false;     // ...or near its rim
};

}  // namespace smart
