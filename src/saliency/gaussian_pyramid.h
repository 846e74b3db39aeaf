// GaussianPyramid: successive 5x5 Gaussian blur and 2:1 subsampling (cv::pyrDown) of an image.
// Input: level 0 (any type pyrDown takes); output: levels 0..n-1, level k about 1/2^k the size.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace smart {

class GaussianPyramid {
 public:
  // Level 0 is a header of base (no copy); the other levels reuse their buffers between calls.
  void build(const cv::Mat& base, int levels);
  const cv::Mat& operator[](int level) const { return levels_[level]; }
  int size() const { return static_cast<int>(levels_.size()); }

 private:
  std::vector<cv::Mat> levels_;
};

}  // namespace smart
