// Ground truth of a fixation from the simulator, as issue 5 defines it: what the left eye's
// optical axis hits, how far that is from the eyes' midpoint, the residual vergence error and each
// eye's pointing error to the object's centre. Input: MujocoHead state; output: FixationTruth
// (head/ground_truth.h). SimulatorGroundTruth offers them through the GroundTruth interface.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>

#include "head/ground_truth.h"
#include "head/stereo_frame.h"
#include "sim/mujoco_head.h"

namespace smart {

// The first surface along a camera's optical axis: its world point and object (may be none).
struct AxisHit {
  Eigen::Vector3d point = Eigen::Vector3d::Constant(NAN);
  const SceneObject* object = nullptr;
  int geom = -1;  // MuJoCo geom id of the surface hit (-1: none, the ray goes to the sky)
  bool hit = false;
};
AxisHit castOpticalAxis(const MujocoHead& head, Eye eye);
// The first surface along the ray of one pixel (integer pixel centre convention of the SM:
// pixel (x, y) is the ray through continuous coordinates (x + 0.5, y + 0.5)) of an image of
// width x height: what a rejected candidate's master region was on.
AxisHit castPixelRay(const MujocoHead& head, Eye eye, int width, int height, double x, double y);
// The first surface along a ray given in an eye's camera frame (x right, y down, z forward):
// the ray of a pixel through a lens model (SimulatedCameras::ray).
AxisHit castCameraRay(const MujocoHead& head, Eye eye, const Eigen::Vector3d& ray_camera);

// The world surface a ray met, by geom name: "sky" (nothing), "floor" ("floor", "ground"),
// "wall" ("back_wall"), "pillar" ("pillar_*", the busy background's) or "other" (any other geom).
inline constexpr std::array<const char*, 5> kWorldSurfaces = {"wall", "floor", "pillar", "sky",
                                                              "other"};
std::string worldSurfaceOf(const MujocoHead& head, const AxisHit& hit);

FixationTruth fixationTruth(const MujocoHead& head);

// The class of the object under image point (x, y) of a rendered eye image (its segmentation),
// or "" for background (floor, walls, sky, head) and points outside the image.
std::string objectClassAt(const EyeImage& eye, const MujocoHead& head, double x, double y);

}  // namespace smart
