// SymmetryNetwork: a Fukushima-style (2005) network that responds on symmetry axes (Fig. 4).
// Input: rectified orientation responses (0/45/90/135 deg) at three successive pyramid levels
// s, s+1, s+2; output: the symmetry-axis map at level s. Layers in docs/SALIENCY.md.
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "saliency/feature_extraction.h"

namespace smart {

// The network's axes: symmetry about lines at 0, 45, 90, 135 degrees through each pixel.
inline constexpr int kSymmetryAxes = 4;
inline constexpr int kSymmetryScales = 3;  // the three successive pyramid levels

using OrientationMaps = std::array<cv::Mat, kOrientations>;

class SymmetryNetwork {
 public:
  // level_s, level_s1, level_s2: |Gabor| maps (LevelFeatures::orientation) at levels s, s+1, s+2.
  // out: CV_32FC1 at level s, >= 0, large on axes with mirrored edges on both sides.
  void compute(const OrientationMaps& level_s, const OrientationMaps& level_s1,
               const OrientationMaps& level_s2, cv::Mat& out);

 private:
  // Layer 2 (complex cells): each scale's orientation maps blurred, brought to level s and
  // padded by the largest offset so that shifted views need no bounds checks.
  std::array<OrientationMaps, kSymmetryScales> complex_;
  cv::Mat resized_, product_, axis_;
};

}  // namespace smart
