// ObjectAim: where on the landmark's object the eyes verge, and how far the fixated object
// reaches. The paper verges on the salient landmark itself; here the eyes aim at the middle of
// the object under it (its disparity-specific pixels, stereo/object_centre.h), found when the
// landmark is chosen and again near convergence (a deviation: docs/STEREO.md). In: both images,
// the tracked landmark. Out: the aim's offset from it, the object, the fixation's IOR extent.
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "controllers/convergence.h"
#include "controllers/vergence_params.h"
#include "stereo/landmark_selector.h"
#include "stereo/landmark_tracker.h"
#include "stereo/object_centre.h"
#include "stereo/zero_disparity.h"

namespace smart {

// The landmark the eyes verge on: tracked at `feature`, aimed at `position` = feature + offset.
struct AimedLandmark {
  Eye master = Eye::Left;
  cv::Point2d feature[2];   // the tracked landmark in each eye (pixel centres at integers)
  cv::Point2d offset;       // from the landmark to where the eyes verge (the object's middle)
  cv::Point2d position[2];  // where the eyes verge
  int masterIndex() const { return static_cast<int>(master); }
  // Takes the feature from the tracker; the position follows it by the offset.
  void follow(const LandmarkTracker& tracker);
};

// The object under a point seen in both eyes (`at` per eye, `master` the reference), looked for
// in a square of half side half_window_px around it, its silhouette grown in fill_half_px (0:
// twice as large).
ObjectCentre findObjectAround(ObjectCentreFinder& finder, const std::array<cv::Mat, 2>& color,
                              Eye master, const cv::Point2d (&at)[2], int half_window_px,
                              int fill_half_px = 0);

class ObjectAim {
 public:
  ObjectAim(const AimParams& params, const ObjectCentreParams& object);

  // At the choice of landmark l: the offset from it to its object's middle; zero when none is
  // found, for a blob track (a plain face's blob centroid is its middle already) or when
  // AimParams::at_object_centre is off. The re-aim near convergence is armed again.
  cv::Point2d offsetAtChoice(const std::array<cv::Mat, 2>& color, const StereoLandmark& l,
                             const LandmarkTracker& tracker, double ior_radius_px);

  // Once per landmark, when both eyes are within reaim_within_deg horizontally and the images
  // are smeared by at most reaim_max_smear_px (smear_px: the gaze's turn over the frame's
  // exposure): the object's middle is found again (close to it the object is near both eyes'
  // centres, seen alike and sharp) and the aim moves there, the template track moving inside it
  // where it has texture. True when the aim moved.
  bool reaimNearConvergence(const std::array<cv::Mat, 2>& color, const ConvergenceReading& error,
                            double smear_px, double ior_radius_px, LandmarkTracker& tracker,
                            AimedLandmark& aim);

  // The aim moves onto the object's middle, the track inside it where the middle has texture (a
  // template cut there) or, with to_blob, onto the face's blob where it is plain: the re-aim's
  // move, ungated. True when the aim or the track moved.
  bool moveInside(const std::array<cv::Mat, 2>& color, double ior_radius_px,
                  LandmarkTracker& tracker, AimedLandmark& aim, bool to_blob = true);

  // While pursuing: the aim moves onto the object's middle (found as the re-aim finds it) when
  // that is more than 0.3 px and less than an IOR radius away; the track is left as it is. A
  // blob's centroid is the middle of its lit part: a ball lit from above is aimed above its
  // centre. True when the aim moved.
  bool recentre(const std::array<cv::Mat, 2>& color, double ior_radius_px,
                const LandmarkTracker& tracker, AimedLandmark& aim);

  // The fixation's IOR extent (px): what the tracker followed, the surface around the aimed point
  // with zero disparity, or the object's reach from it (the silhouette `here`, or the
  // disparity-specific pixels in a wider window), whichever is larger; the last two at most
  // 1.5 IOR radii. A disc smaller than the object lets another spot of it be the next landmark.
  double convergedExtentPx(const std::array<cv::Mat, 2>& color, const AimedLandmark& aim,
                           const ObjectCentre& here, const LandmarkTracker& tracker,
                           double ior_radius_px);

 private:
  // The object's middle around the aim (the re-aim's window) and the offset to it from the
  // master's aimed point; false when none is found or it is an IOR radius or more away.
  bool offsetToMiddle(const std::array<cv::Mat, 2>& color, const AimedLandmark& aim,
                      double ior_radius_px, ObjectCentre& centre, cv::Point2d& offset);

  AimParams params_;
  ObjectCentreFinder object_centre_;
  ZeroDisparityFilter zero_disparity_;
  bool reaimed_ = false;
};

}  // namespace smart
