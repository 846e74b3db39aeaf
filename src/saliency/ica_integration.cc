#include "saliency/ica_integration.h"

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace smart {

IcaIntegrator::IcaIntegrator(IcaFilters filters) : filters_(std::move(filters)) {
  require(filters_.patch_size > 0 && filters_.unmixing.cols() == filters_.patchDimension(),
          "IcaIntegrator: filters are empty or inconsistent");
}

void IcaIntegrator::apply(const std::array<const cv::Mat*, 4>& maps, cv::Mat& saliency) {
  const int k = filters_.patch_size, half = k / 2;
  const int rows = maps[0]->rows, cols = maps[0]->cols;
  const int pixels = rows * cols;
  const int dim = filters_.patchDimension();
  for (int r = 0; r < kIcaChannels; ++r)
    cv::copyMakeBorder(*maps[r], padded_[r], half, half, half, half, cv::BORDER_REFLECT);
  // One row per map pixel: its k x k neighbourhood in each channel, channel-major, as in the
  // training patches (ica_training.cc).
  patches_.resize(pixels, dim);
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      float* row = patches_.data() + static_cast<Eigen::Index>(y * cols + x) * dim;
      for (int r = 0; r < kIcaChannels; ++r) {
        for (int dy = 0; dy < k; ++dy) {
          const float* src = padded_[r].ptr<float>(y + dy) + x;
          for (int dx = 0; dx < k; ++dx) *row++ = src[dx];
        }
      }
    }
  }
  responses_.noalias() = patches_ * filters_.unmixing.transpose();
  rectified_.create(rows, cols, CV_32FC1);
  const float inv_scale = static_cast<float>(1.0 / filters_.response_scale);
  for (int y = 0; y < rows; ++y) {
    float* out = rectified_.ptr<float>(y);
    for (int x = 0; x < cols; ++x)
      out[x] = responses_.row(y * cols + x).cwiseAbs().sum() * inv_scale;
  }
  // Pooling over the filters' support (like complex cells pooling rectified simple cells): the
  // rectified responses of band-pass filters peak on an object's rim, their pooled sum on the
  // object, which is where the scan path should look.
  cv::GaussianBlur(rectified_, saliency, cv::Size(k, k), k / 3.0, k / 3.0, cv::BORDER_REFLECT);
}

}  // namespace smart
