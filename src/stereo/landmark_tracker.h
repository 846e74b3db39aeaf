// LandmarkTracker: follows a verified landmark in both eyes frame after frame while they verge.
// Plain faces are localised by their blob's centroid (BlobLocalizer), textured ones by colour
// NCC of a template cut from the master image; each gives a sub-pixel position per eye.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <string>

#include "stereo/blob_localizer.h"
#include "stereo/landmark_selector.h"

namespace smart {

struct TrackerParams {
  int template_half_min = 7;  // px at 320 wide; grows until the template has contrast
  int template_half_max = 40;
  double template_min_contrast = 6.0;
  int search_x = 24, search_y = 8;  // px at 320 wide around the predicted position
  double min_ncc = 0.6;             // below: lost
  // A template re-anchored inside an object must localise it: shifted by
  // reanchor_structure_shift_px (at 320 wide) along x or along y, it matches itself with NCC at
  // most reanchor_max_self_ncc (the inside of a plain shaded cylinder matches itself all along
  // its height, so a track there slides with the image noise; the track is left as it was).
  int reanchor_structure_shift_px = 3;
  double reanchor_max_self_ncc = 0.9;
  // While either eye's gaze (neck + eye pan) turns faster than this (rad/s) its exposure is
  // smeared by the turn: a landmark lost then is coasted on (the eyes finish the commanded
  // turn, as vision is suppressed during a saccade) for at most coast_max_frames in a row.
  double coast_min_gaze_speed_rad_s = 0.5;
  int coast_max_frames = 3;
  // A blob track whose face is not where it should be (its blob there is another face: an arm
  // that swings in front of a walker's torso, its lit side cut from the rest by a shading step)
  // looks for it at the eight points this share of the reference blob's box around the
  // prediction, and takes the agreeing blob nearest the prediction. 0: not.
  double blob_reseed_box_share = 0.25;
  BlobParams blob;
};

class LandmarkTracker {
 public:
  enum class Mode { Blob, Template };

  explicit LandmarkTracker(const TrackerParams& params = {})
      : params_(params), blobs_(params.blob) {}

  // Starts on a verified landmark in images (both eyes, CV_8UC3). Returns false, with the reason,
  // when the landmark can be localised neither as a blob nor by a template.
  bool start(const std::array<cv::Mat, 2>& images, const StereoLandmark& landmark,
             std::string* reason);

  // Localises the landmark in both eyes near predicted[] (pixel centres at integers). Returns
  // false when it is lost in either eye; positions are updated where found.
  bool update(const std::array<cv::Mat, 2>& images, const std::array<cv::Point2d, 2>& predicted);

  // Re-anchors a template track inside the object, once the eyes are close: a new template of
  // half-size at most max_half, cut from the master image at at[master] (the object's middle,
  // where no background of another disparity is in it), found in the slave near at[slave]; when
  // the inside is plain, the face's blob in each eye (blob mode from then on). False, the track
  // unchanged, in blob mode, when neither is found, or when the template has no structure along
  // a direction (TrackerParams::reanchor_max_self_ncc). A template on a near object's silhouette is
  // half background: its match in the slave is a compromise between the two disparities, pixels off
  // the object's. With to_blob false a plain inside is not taken (false): a template track stays
  // one.
  bool reanchorInside(const std::array<cv::Mat, 2>& images, Eye master,
                      const std::array<cv::Point2d, 2>& at, int max_half, bool to_blob = true);

  // A target that moves changes its size in the image (approaching, it grows fourfold from 2.5
  // to 1.2 m): after every frame it is found in, a blob track takes that frame's blob (the
  // reference eye's) as the reference the next is compared with. A template track is left as
  // it is (a re-cut template drifts). Off (the default) while verging on a still landmark.
  // An adaptive blob track also keeps the blob it had when it was made adaptive (the anchor): a
  // face an occluder cut down frame by frame (a walker behind a bottle) comes out whole again
  // at once, and agrees with the anchor where it no longer agrees with the last cut blob.
  void setAdaptive(bool on) {
    if (on && !adaptive_) anchor_blob_ = reference_blob_;
    adaptive_ = on;
  }

  // A template track of a target that moves in depth: its template is matched at `scale` times
  // the size it was cut at (cut at 1.7 m, the target now at 2.3 m: 0.74), resized from the cut
  // (a re-cut template drifts) once the scale differs by 3 % from the one in use. A new cut
  // starts at 1. Blob tracks are left alone (their reference adapts: setAdaptive).
  void setTemplateScale(double scale);
  // How many templates were cut so far (start, reanchorInside): a new count is a new template.
  int templateCuts() const { return cuts_; }

  // This tracker becomes a copy of `other`'s track (its template copied into this one's own
  // buffer, which is reused when the sizes agree): a second track of the same landmark that
  // goes on independently (FixationWatch).
  void copyStateFrom(const LandmarkTracker& other);

  Mode mode() const { return mode_; }
  cv::Point2d position(int eye) const { return position_[eye]; }
  // How well each eye's view agrees with the reference: NCC (template) or 1 for an agreeing blob.
  double score(int eye) const { return score_[eye]; }
  // Radius (px) of the disc that covers what is tracked: the blob's box or the template.
  double extentPx() const { return extent_px_; }

 private:
  double scaled(int px) const;
  // Blob mode from two agreeing blobs (mi: the master's index).
  void startBlob(const Blob& master_blob, const Blob& slave_blob, int mi);
  bool updateBlob(const std::array<cv::Mat, 2>& images,
                  const std::array<cv::Point2d, 2>& predicted);
  // The face near `predicted` in image: the blob there, at the last position, or around it
  // (TrackerParams::blob_reseed_box_share); invalid when none agrees with the reference.
  Blob findReferenceBlob(const cv::Mat& image, cv::Point2d predicted, cv::Point2d last);
  bool updateTemplate(const std::array<cv::Mat, 2>& images,
                      const std::array<cv::Point2d, 2>& predicted);

  TrackerParams params_;
  BlobLocalizer blobs_;
  Mode mode_ = Mode::Template;
  bool adaptive_ = false;
  int reference_eye_ = 0;
  Blob reference_blob_;
  Blob anchor_blob_;  // setAdaptive
  // Whether b is the face tracked: it agrees with the reference (or, adaptive, the anchor).
  bool isReferenceFace(const Blob& b) const;
  cv::Mat template_;
  cv::Mat scaled_template_;  // template_ at template_scale_ (setTemplateScale), when not 1
  double template_scale_ = 1;
  int cuts_ = 0;
  const cv::Mat& activeTemplate() const {
    return template_scale_ == 1 ? template_ : scaled_template_;
  }
  void cutTemplate(const cv::Mat& patch);
  cv::Mat scratch_;
  int width_ = 320;
  cv::Point2d position_[2];
  double score_[2] = {0, 0};
  double extent_px_ = 0;
};

}  // namespace smart
