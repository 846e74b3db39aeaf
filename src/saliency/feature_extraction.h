// FeatureExtractor: the retina/LGN and V1 features of one pyramid level (paper Fig. 3).
// Input: a CV_32FC3 BGR (or CV_32FC1 grey) level in [0, 1]; output: intensity I, edge E,
// red-green RG and blue-yellow BY opponency, and Gabor energy at orientations 0/45/90/135 deg.
#pragma once

#include <array>
#include <opencv2/core.hpp>

namespace smart {

inline constexpr int kOrientations = 4;  // edge directions 0, 45, 90, 135 degrees

struct LevelFeatures {
  cv::Mat intensity;    // (r + g + b) / 3
  cv::Mat edge;         // I minus its Gaussian blur: the on-centre/off-surround edge signal
  cv::Mat red_green;    // R - G of Itti et al. 1998 (hue normalised by intensity)
  cv::Mat blue_yellow;  // B - Y
  // |even Gabor * E| for edges running along 0, 45, 90, 135 degrees (0 = horizontal edge,
  // 90 = vertical; the mirror pairs the symmetry network uses are the same in either handedness).
  std::array<cv::Mat, kOrientations> orientation;
};

class FeatureExtractor {
 public:
  FeatureExtractor();
  // with_color false: RG and BY are left untouched (grey input, or levels colour does not use).
  // with_orientation false: orientation left untouched.
  void compute(const cv::Mat& level, LevelFeatures& out, bool with_color,
               bool with_orientation) const;

 private:
  std::array<cv::Mat, kOrientations> even_kernels_, odd_kernels_;
  mutable cv::Mat blurred_, even_, odd_;
};

}  // namespace smart
