// GroundTruth: what a simulator knows about the scene behind a head's images and its cameras do
// not: the object under a ray, its depth, the pointing error. For logs and evaluations only (the
// controller never sees it); null where no simulator renders the images (the real cameras).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>

#include "head/head_joints.h"

namespace smart {

struct FixationTruth {
  std::string object;  // object under the left eye's optical axis ("" = none: world/sky)
  std::string object_class;
  double depth_m = NAN;  // midpoint of the two cameras -> where the left axis meets a surface
  // Residual horizontal disparity at the image centre: per eye, the horizontal angle between its
  // optical axis and the surface point the other eye's axis meets; the mean of both, degrees.
  double vergence_error_deg = NAN;
  double pointing_error_deg[2] = {NAN, NAN};  // left, right: axis vs ray to the object's centre
};

// Where an object is against the eyes' lines of sight (pursuit's scores).
struct ObjectTruth {
  double t = 0;  // the simulator's time of this truth
  // The object's body frame (world, m); of an object of several parts, the centre of the part
  // nearest the gaze (GroundTruth::objectTruth).
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  // The centre's angles off each eye's optical axis (left, right): horizontal (positive to the
  // right in the image), vertical (positive down), and the angle between axis and ray (deg).
  double horizontal_deg[2] = {NAN, NAN}, vertical_deg[2] = {NAN, NAN};
  double pointing_error_deg[2] = {NAN, NAN};
  // Its distance from the cameras' midpoint (m), and the eyes' vergence error at it: the
  // difference of the two horizontal angles (deg; zero when both axes pass through the centre
  // or miss it alike).
  double distance_m = NAN;
  double vergence_error_deg = NAN;
  // The gaze's and the centre's azimuth and elevation from the cameras' midpoint, head base
  // frame (deg): the cyclopean gaze is the mean of both axes.
  double gaze_azimuth_deg = NAN, gaze_elevation_deg = NAN;
  double azimuth_deg = NAN, elevation_deg = NAN;
};

class GroundTruth {
 public:
  virtual ~GroundTruth() = default;

  // The fixation at the head's current pose (the angles the frame's images were taken at).
  // Out: the object under the left axis, its depth, the vergence and pointing errors.
  virtual FixationTruth fixation() const = 0;
  // The object under an eye's optical axis at the current pose.
  // In: the eye. Out: the object's name, "" for none (world, sky).
  virtual std::string objectOnAxis(Eye eye) const = 0;
  // The object seen at pixel (x, y) of an eye's image (pixel centre convention of the SM).
  // In: the eye and the pixel. Out: the object's name, "" for none: what a candidate was on.
  virtual std::string objectAt(Eye eye, double x, double y) const = 0;
  // Whether any pixel of an eye's image at the current pose shows an object (renders its
  // segmentation). In: the eye and the object's name. Out: true when seen; false for "".
  virtual bool objectInView(Eye eye, const std::string& object) = 0;
  // Where a named object is now against the eyes' axes; none for an unknown name. An object of
  // several parts (geoms: a figure's torso, head, limbs) is measured at the part the gaze is
  // nearest to; one of a single part at its body frame.
  virtual std::optional<ObjectTruth> objectTruth(const std::string& object) const = 0;
};

}  // namespace smart
