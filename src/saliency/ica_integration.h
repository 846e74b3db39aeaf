// IcaIntegrator: Eq. 1, the saliency map as the sum over channels r of the feature maps I_r
// convolved with the learned filters ICs_r, rectified and summed over the components i.
// Input: the four conspicuity maps (I, O, S, C) at map scale; output: SM (CV_32FC1).
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>

#include "saliency/ica_filters.h"

namespace smart {

class IcaIntegrator {
 public:
  IcaIntegrator() = default;
  explicit IcaIntegrator(IcaFilters filters);
  const IcaFilters& filters() const { return filters_; }

  // maps in the order I, O, S, C, same size. SM = G * sum_i |sum_r I_r * ICs_ri| / response_scale
  // (Eq. 1; the absolute value because an ICA filter's sign is arbitrary, G a Gaussian of the
  // filters' size that pools the rectified responses).
  void apply(const std::array<const cv::Mat*, 4>& maps, cv::Mat& saliency);

 private:
  IcaFilters filters_;
  // All filters as one GEMM over the patches (im2col): faster than 4 x components filter2D calls.
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> patches_, responses_;
  std::array<cv::Mat, 4> padded_;
  cv::Mat rectified_;
};

}  // namespace smart
