// Convergence tests of the vergence loop that go beyond "the error is small": an eye that hunts
// across its landmark by whole pixels is on it; a converged point in a fixated region is a return.
#pragma once

#include <Eigen/Core>
#include <span>

namespace smart {

// True when the last `frames` errors (degrees, newest last) are all smaller than one pixel
// (`pixel_deg`) and lie on both sides of zero: the eye has been on either side of its landmark
// within the image's resolution, and the measured position cannot tell it closer.
bool huntsAcrossZero(std::span<const double> errors_deg, int frames, double pixel_deg);

// True when `point`, seen from `eye` (all in one frame, metres), lies in the fixated region
// around `region_point`: within `angular_radius` (radians) of its direction and within
// `depth_ratio` of its distance (|d_point / d_region - 1| < depth_ratio). Inhibition of return
// judged where the eyes converged, not where the landmark was chosen.
bool liesInFixatedRegion(const Eigen::Vector3d& eye, const Eigen::Vector3d& point,
                         const Eigen::Vector3d& region_point, double angular_radius,
                         double depth_ratio);

}  // namespace smart
