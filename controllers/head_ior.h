// HeadIor: inhibition of return kept in head coordinates (paper section 3: the converged region
// is masked by IOR and the search goes on). In: places, head-base points with an angular radius,
// for the rest of the run (fixations) or for a while (rejections). Out: both eyes' scan paths
// inhibited where the places project at the current joints, and whether a converged point
// returns to a fixated region. Also the two pinhole projections between an eye and the head.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <opencv2/core.hpp>
#include <optional>
#include <span>
#include <vector>

#include "controllers/vergence_params.h"
#include "core/pinhole_camera.h"
#include "head/head_kinematics.h"
#include "saliency/scan_path.h"

namespace smart {

struct IorPlace {
  Eigen::Vector3d base_point;  // head-base frame, metres
  double angular_radius;       // radians
  double expires = INFINITY;   // backend time; rejected or lost candidates are masked a while
  int fixation = -1;           // the fixation's index, for a fixated region
};

class HeadIor {
 public:
  HeadIor(const HeadKinematics& kinematics, const IorParams& params)
      : kinematics_(kinematics), params_(params) {}

  // Masks a place until `expires` (default: for the rest of the run).
  void add(const Eigen::Vector3d& base_point, double angular_radius, double expires = INFINITY,
           int fixation = -1) {
    places_.push_back({base_point, angular_radius, expires, fixation});
  }
  // Masks a rejected or lost candidate for IorParams::rejected_s from now.
  void addTemporary(const Eigen::Vector3d& base_point, double angular_radius, double now) {
    add(base_point, angular_radius, now + params_.rejected_s);
  }
  // Forgets the places whose time is up.
  void expire(double now);
  // When everything is masked the search has run out: forget the temporary places first, else
  // the oldest one.
  void relieve();
  void clear() { places_.clear(); }

  // Inhibits every place in front of the eye's camera in its scan path, a disc of the place's
  // angular radius at the camera's focal length.
  void inhibit(ScanPath& scan, Eye eye, const JointVector& q, const PinholeCamera& camera) const;
  // The fixated region a point (head-base frame) seen from the eye falls in: within its disc and
  // at its depth (IorParams::return_depth_ratio); null for none.
  const IorPlace* fixatedRegionAt(Eye eye, const JointVector& q,
                                  const Eigen::Vector3d& point) const;
  std::span<const IorPlace> places() const { return places_; }

 private:
  HeadKinematics kinematics_;
  IorParams params_;
  std::vector<IorPlace> places_;
};

// True when `point`, seen from `eye` (all in one frame, metres), lies in the fixated region
// around `region_point`: within `angular_radius` (radians) of its direction and within
// `depth_ratio` of its distance (|d_point / d_region - 1| < depth_ratio). Inhibition of return
// judged where the eyes converged, not where the landmark was chosen.
bool liesInFixatedRegion(const Eigen::Vector3d& eye, const Eigen::Vector3d& point,
                         const Eigen::Vector3d& region_point, double angular_radius,
                         double depth_ratio);

// A head-base point projected into an eye's image (pixel centres at integers); none when it is
// less than 5 cm in front of the camera.
std::optional<cv::Point2d> projectToEye(const HeadKinematics& kinematics,
                                        const PinholeCamera& camera, Eye eye, const JointVector& q,
                                        const Eigen::Vector3d& point);
// The head-base point `distance` metres along the eye's line of sight through an image position:
// the IOR of a region that has no depth (rejected, lost).
Eigen::Vector3d pointAlongSight(const HeadKinematics& kinematics, const PinholeCamera& camera,
                                Eye eye, const JointVector& q, cv::Point2d index_px,
                                double distance);

}  // namespace smart
