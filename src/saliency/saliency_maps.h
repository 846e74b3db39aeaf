// SaliencyMaps: the output of SaliencyMapBuilder for one image: the four conspicuity maps
// I, C, O, S and the saliency map SM, all CV_32FC1 at one common map scale (1/4 of the input).
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "saliency/saliency_params.h"

namespace smart {

// The conspicuity maps are outputs of Itti's N(.) operator and lie in [0, 1]: each map is scaled
// so that its maximum is 1 and then weighted by (1 - mean of its other local maxima)^2, so a map
// with one strong peak keeps it near 1 and a map with many equal peaks is low everywhere (a flat
// image gives zeros). SM: Ico, Icos = mean of the maps used, in [0, 1]; IcosIca = Eq. 1 divided by
// the filter file's response_scale, about [0, 1] (may exceed 1 on unusual images).
struct SaliencyMaps {
  cv::Mat intensity;    // I
  cv::Mat color;        // C (red-green and blue-yellow opponency)
  cv::Mat orientation;  // O (Gabor 0/45/90/135 degrees)
  cv::Mat symmetry;     // S (Fukushima-style symmetry axis network); zeros when model is Ico
  cv::Mat saliency;     // SM
  // M, the motion conspicuity map (MotionConspicuity), already added into SM; empty when the
  // motion map is off or the maps are of a single image.
  cv::Mat motion;
  SaliencyModel model = SaliencyModel::IcosIca;
  cv::Size image_size;  // the input image's size in pixels
  // The input image as given (a header sharing its pixels, no copy): colour patches of attended
  // regions are cut from it. If the caller overwrites its buffer, the patches see the new pixels.
  cv::Mat image;

  // The four conspicuity maps in the order I, O, S, C (Eq. 1's channels, the feature patches').
  std::array<const cv::Mat*, 4> conspicuityMaps() const {
    return {&intensity, &orientation, &symmetry, &color};
  }
  cv::Size mapSize() const { return saliency.size(); }
  // Input-image pixels per map pixel along x and y (about 4).
  double scaleX() const { return double(image_size.width) / saliency.cols; }
  double scaleY() const { return double(image_size.height) / saliency.rows; }
  // Map pixel (continuous, pixel centres at integers) to input-image pixel and back.
  cv::Point2d mapToImage(cv::Point2d map_px) const {
    return {(map_px.x + 0.5) * scaleX() - 0.5, (map_px.y + 0.5) * scaleY() - 0.5};
  }
  cv::Point2d imageToMap(cv::Point2d image_px) const {
    return {(image_px.x + 0.5) / scaleX() - 0.5, (image_px.y + 0.5) / scaleY() - 0.5};
  }
};

}  // namespace smart
