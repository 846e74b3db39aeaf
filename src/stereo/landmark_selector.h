// LandmarkSelector: the stereo landmark of paper section 3.1. The master eye is the one with
// the larger maximum saliency; the slave eye's successive regions within a y threshold of a master
// region are candidates, verified by NCC of the IOR regions; depth decides with S*exp(-z/tau).
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "head/head_kinematics.h"
#include "saliency/scan_path.h"
#include "stereo/blob_localizer.h"
#include "stereo/template_matching.h"
#include "stereo/triangulation.h"

namespace smart {

struct LandmarkParams {
  // Master regions considered per selection: all of the scan path's search regions, so that
  // the depth term chooses among every verified one (with 3, the nearest object was first in
  // 10 of 40 scenes, with all 8 in 13; without the term in 4: docs/STEREO.md).
  int master_regions = 8;
  int slave_regions = 8;               // successive slave regions compared with each
  double y_threshold_fraction = 0.05;  // |y_master - y_slave| limit, fraction of image height
  // Verification: the central part of the master's IOR region (half the IOR radius on a side)
  // is searched by colour NCC inside the candidate's IOR region; this score or better verifies,
  // and the best slave patch, searched back in the master, must land within consistency_px of
  // where it came from (a left-right check that unmasks matches on repetitive or flat areas).
  double verify_min_ncc = 0.8;
  double consistency_px = 1.5;
  double min_uniqueness = 0.12;  // best NCC minus the runner-up elsewhere in the search window
  // The match must lie this near the master landmark's epipolar segment (index px): the y
  // threshold admits a slave region, the head's geometry decides where its match can be. Covers
  // the master peak's sub-pixel error and, on the real head, its calibration.
  double epipolar_tolerance_px = 3.0;
  double min_contrast = 8.0;  // grey-level std dev the master patch needs to be compared
  double min_depth_m = 0.15, max_depth_m = 30.0;  // plausible triangulated depths
  // Plain faces have nothing to correlate: their IOR regions are compared by the blob around
  // each region's peak (area within a factor, mean colour close, centroids within the y band);
  // so are patches whose NCC is too low (on a rim, the background behind moves differently).
  BlobParams blob;
  // Stereo SM time constant (section 2.4), metres: S * exp(-z / tau). The paper gives no value;
  // 0.5 m makes an object at 0.5 m e times as salient as one at 1 m, so near things pop out.
  double tau_m = 0.5;
};

// One eye's attended regions for this frame, rank order.
struct EyeRegions {
  std::vector<AttendedRegion> regions;
  double max_saliency() const { return regions.empty() ? 0.0 : regions.front().saliency; }
};

struct StereoLandmark {
  Eye master = Eye::Left;
  AttendedRegion master_region;
  cv::Point2d position[2];  // sub-pixel, pixel centres at integers, per eye (left, right)
  double ncc = 0;
  double saliency = 0;         // bottom-up (+ top-down) SM value in the master eye
  double stereo_saliency = 0;  // saliency * exp(-z / tau)
  StereoPoint point;           // triangulated at the joint angles of the frame
};

struct RejectedCandidate {
  Eye master = Eye::Left;
  AttendedRegion region;
  std::string reason;  // "no slave region within the y threshold", "NCC below threshold", ...
  double best_ncc = -1;
};

struct LandmarkSelection {
  std::optional<StereoLandmark> landmark;
  std::vector<RejectedCandidate> rejected;
};

class LandmarkSelector {
 public:
  explicit LandmarkSelector(const LandmarkParams& params) : params_(params), blobs_(params.blob) {}
  const LandmarkParams& params() const { return params_; }

  // images: both eyes' colour images (CV_8UC3). q: joint angles when they were taken.
  LandmarkSelection select(const std::array<cv::Mat, 2>& images,
                           const std::array<EyeRegions, 2>& regions,
                           const HeadKinematics& kinematics, const JointVector& q,
                           const PinholeCamera& camera);

 private:
  std::optional<StereoLandmark> verifyByBlob(const std::array<cv::Mat, 2>& images,
                                             const std::array<EyeRegions, 2>& regions, Eye master,
                                             const AttendedRegion& m, int n_slave,
                                             double y_threshold);

  // Verifies master region m by template matching in the slave's regions, an epipolar check and
  // a left-right check. False with the reason in `rejected`; `ambiguous` when a larger template
  // may settle it.
  bool verifyByTemplate(const std::array<cv::Mat, 2>& images,
                        const std::array<EyeRegions, 2>& regions, Eye master,
                        const AttendedRegion& m, const cv::Mat& templ, int n_slave,
                        double y_threshold, const HeadKinematics& kinematics, const JointVector& q,
                        const PinholeCamera& camera, StereoLandmark& candidate,
                        RejectedCandidate& rejected, bool& ambiguous);

  LandmarkParams params_;
  cv::Mat scratch_;
  BlobLocalizer blobs_;
};

// Pixel centres at integers (saliency, template matching) <-> continuous pixel coordinates
// (PinholeCamera: pixel i spans [i, i+1)).
inline Eigen::Vector2d toContinuousPixel(cv::Point2d p) { return {p.x + 0.5, p.y + 0.5}; }
inline cv::Point2d toIndexPixel(const Eigen::Vector2d& p) { return {p.x() - 0.5, p.y() - 0.5}; }

}  // namespace smart
