#include "saliency/gaussian_pyramid.h"

#include <opencv2/imgproc.hpp>

namespace smart {

void GaussianPyramid::build(const cv::Mat& base, int levels) {
  levels_.resize(static_cast<size_t>(levels));
  levels_[0] = base;
  for (int k = 1; k < levels; ++k) {
    const cv::Mat& finer = levels_[k - 1];
    // pyrDown's default size ((w+1)/2, (h+1)/2) keeps even the 1-pixel levels valid.
    cv::pyrDown(finer, levels_[k], cv::Size((finer.cols + 1) / 2, (finer.rows + 1) / 2));
  }
}

}  // namespace smart
