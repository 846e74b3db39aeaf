// The joint targets of one vergence step (paper section 3, Fig. 8: each eye turns by the angle of
// its landmark off the optical axis; the neck tilt centres the master's view vertically).
// In: the aimed point in each image, the joint angles, the neck pan target. Out: joint targets.
#pragma once

#include <opencv2/core.hpp>

#include "core/pinhole_camera.h"
#include "head/head_joints.h"

namespace smart {

// Exact pinhole angles (atan((u - cx) / fx), not a linearisation). The neck pan goes to
// neck_pan_target, and the eyes' targets take off what the neck has still to turn towards it,
// so the two do not fight when the neck lags behind (the real head's neck is slow and its angles
// arrive late over the link). Not clamped to the joint limits.
JointVector vergenceTargets(const PinholeCamera& camera, const JointVector& q,
                            const cv::Point2d (&position)[2], Eye master, double neck_pan_target);

}  // namespace smart
