#include "saliency/feature_extraction.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace smart {
namespace {

// Itti et al. 1998: hue is only meaningful where the pixel is bright enough.
constexpr float kColorIntensityThreshold = 0.1f;

}  // namespace

FeatureExtractor::FeatureExtractor() {
  // A quadrature pair of Gabor filters (cosine and sine), wavelength 4 level pixels: one octave
  // band per pyramid level. The energy of the pair peaks on the edge itself instead of rippling
  // beside it, which the symmetry network needs. OpenCV's theta is the direction of the
  // stripes' normal, so an edge along angle a has theta = a + 90 degrees.
  for (int k = 0; k < kOrientations; ++k) {
    const double edge_angle = k * CV_PI / kOrientations;
    for (int phase = 0; phase < 2; ++phase) {
      cv::Mat kernel = cv::getGaborKernel(cv::Size(7, 7), 1.5, edge_angle + CV_PI / 2, 4.0, 0.75,
                                          phase == 0 ? 0.0 : CV_PI / 2, CV_32F);
      kernel -= cv::mean(kernel)[0];  // zero DC: uniform regions give no orientation response
      kernel /= cv::sum(cv::abs(kernel))[0];
      (phase == 0 ? even_kernels_ : odd_kernels_)[k] = kernel;
    }
  }
}

void FeatureExtractor::compute(const cv::Mat& level, LevelFeatures& out, bool with_color,
                               bool with_orientation) const {
  require(level.depth() == CV_32F && (level.channels() == 3 || level.channels() == 1),
          "FeatureExtractor: expected a CV_32FC3 or CV_32FC1 level");
  const int rows = level.rows, cols = level.cols;
  out.intensity.create(rows, cols, CV_32FC1);
  const bool color = with_color && level.channels() == 3;
  if (color) {
    out.red_green.create(rows, cols, CV_32FC1);
    out.blue_yellow.create(rows, cols, CV_32FC1);
  }
  if (level.channels() == 1) {
    // The BGR formula with b = g = r, so a grey image and its BGR copy give identical maps.
    for (int y = 0; y < rows; ++y) {
      const float* p = level.ptr<float>(y);
      float* i_row = out.intensity.ptr<float>(y);
      for (int x = 0; x < cols; ++x) i_row[x] = (p[x] + p[x] + p[x]) * (1.0f / 3.0f);
    }
  } else {
    for (int y = 0; y < rows; ++y) {
      const float* p = level.ptr<float>(y);
      float* i_row = out.intensity.ptr<float>(y);
      float* rg_row = color ? out.red_green.ptr<float>(y) : nullptr;
      float* by_row = color ? out.blue_yellow.ptr<float>(y) : nullptr;
      for (int x = 0; x < cols; ++x) {
        const float b = p[3 * x], g = p[3 * x + 1], r = p[3 * x + 2];
        const float intensity = (r + g + b) * (1.0f / 3.0f);
        i_row[x] = intensity;
        if (!color) continue;
        if (intensity < kColorIntensityThreshold) {
          rg_row[x] = by_row[x] = 0;
          continue;
        }
        // Broadly tuned channels R, G, B, Y of Itti et al. 1998 on intensity-normalised r, g, b.
        const float inv = 1.0f / (3.0f * intensity);
        const float rn = r * inv, gn = g * inv, bn = b * inv;
        const float R = std::max(0.0f, rn - (gn + bn) * 0.5f);
        const float G = std::max(0.0f, gn - (rn + bn) * 0.5f);
        const float B = std::max(0.0f, bn - (rn + gn) * 0.5f);
        const float Y = std::max(0.0f, (rn + gn) * 0.5f - std::abs(rn - gn) * 0.5f - bn);
        rg_row[x] = R - G;
        by_row[x] = B - Y;
      }
    }
  }
  // E: difference of the intensity and its blur (retinal centre-surround), input to V1 cells.
  cv::GaussianBlur(out.intensity, blurred_, cv::Size(5, 5), 1.0, 1.0, cv::BORDER_REFLECT);
  cv::subtract(out.intensity, blurred_, out.edge);
  if (!with_orientation) return;
  for (int k = 0; k < kOrientations; ++k) {
    // Simple cells: the local energy sqrt(even^2 + odd^2) of the quadrature pair.
    cv::filter2D(out.edge, even_, CV_32F, even_kernels_[k], cv::Point(-1, -1), 0,
                 cv::BORDER_REFLECT);
    cv::filter2D(out.edge, odd_, CV_32F, odd_kernels_[k], cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    cv::magnitude(even_, odd_, out.orientation[k]);
  }
}

}  // namespace smart
