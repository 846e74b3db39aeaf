// FixedPairLandmarks: the landmark selection and verification of section 3.1 on a fixed stereo
// pair of photographs (parallel cameras, no motors): verified landmarks with disparity and depth.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "core/pinhole_camera.h"
#include "head/head_defaults.h"
#include "saliency/saliency_map_builder.h"
#include "stereo/landmark_selector.h"

namespace smart {

struct FixedPairOptions {
  double baseline_m = kDefaultBaselineM;  // between the optical centres, cameras parallel
  double hfov_deg = 50.0;                 // horizontal field of view (the SMART head's eye cameras)
  int landmarks = 5;                      // verified landmarks wanted
  int search_regions = 8;                 // regions taken from each eye's scan path per selection
  int max_selections = 20;                // selections tried before giving up
  double object_window_ior_radii = 0.6;   // ObjectCentre window half side, in IOR radii
  LandmarkParams landmark;
};

struct FixedPairLandmark {
  // Positions per eye (pixel centres at integers): the middle of the landmark's object when it
  // can be told (ObjectCentre), else the salient spot; NCC, saliency, triangulated point.
  StereoLandmark landmark;
  double disparity_px = 0;  // x_left - x_right (positive in front of parallel cameras)
  double z_m = 0;           // depth along the optical axes: f * baseline / disparity
};

struct FixedPairResult {
  PinholeCamera camera;
  std::vector<FixedPairLandmark> landmarks;  // in order of selection (stereo saliency first)
  std::vector<RejectedCandidate> rejected;
  std::array<SaliencyMaps, 2> maps;  // bottom-up SM of each eye
};

// left/right: CV_8UC3 of the same size. Throws SmartError for images of different sizes or an
// empty image, a baseline <= 0, or a field of view outside (1, 179) degrees.
FixedPairResult findFixedPairLandmarks(const cv::Mat& left, const cv::Mat& right,
                                       const FixedPairOptions& options,
                                       const SaliencyParams& saliency);

}  // namespace smart
