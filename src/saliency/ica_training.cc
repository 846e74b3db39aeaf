#include "saliency/ica_training.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.h"
#include "saliency/ica_integration.h"

namespace smart {

IcaFilters trainIcaFilters(const std::vector<SaliencyMaps>& training,
                           const IcaTrainingOptions& options, FastIcaResult* diagnostics) {
  const int k = options.patch_size, half = k / 2;
  require(k >= 1 && k % 2 == 1, "ica-train: patch size must be odd, got " + std::to_string(k));
  const int dim = kIcaChannels * k * k;
  std::mt19937_64 rng(options.seed);
  std::vector<float> columns;
  long count = 0;
  for (const SaliencyMaps& maps : training) {
    const auto channels = maps.conspicuityMaps();
    const int rows = maps.saliency.rows, cols = maps.saliency.cols;
    if (rows < k || cols < k) continue;
    std::uniform_int_distribution<int> pick_x(half, cols - 1 - half), pick_y(half, rows - 1 - half);
    for (int p = 0; p < options.patches_per_image; ++p) {
      const int cx = pick_x(rng), cy = pick_y(rng);
      // Each patch and its three mirror images (flipped in x, in y, in both): image statistics
      // are mirror-symmetric, and a filter bank learned from few images otherwise is not, which
      // shifts Eq. 1's peaks off the objects (by up to half a filter) in a scale-dependent way.
      for (int mirror = 0; mirror < 4; ++mirror) {
        const int sx = (mirror & 1) ? -1 : 1, sy = (mirror & 2) ? -1 : 1;
        // Channel-major, each k x k row-major: the layout IcaIntegrator uses.
        for (const cv::Mat* channel : channels)
          for (int dy = -half; dy <= half; ++dy)
            for (int dx = -half; dx <= half; ++dx)
              columns.push_back(channel->ptr<float>(cy + sy * dy)[cx + sx * dx]);
        ++count;
      }
    }
  }
  require(count >= 2 * dim, "ica-train: " + std::to_string(count) + " patches, need at least " +
                                std::to_string(2 * dim) + " (more or larger images)");
  const Eigen::Map<const Eigen::MatrixXf> samples(columns.data(), dim, count);
  // Flat images (no contrast in any feature map) leave nothing to learn: FastICA would return
  // filters of zeros, which later turn every map into noise scaled up by the response scale.
  const Eigen::VectorXf centre = samples.rowwise().mean();
  const double variance = (samples.colwise() - centre).squaredNorm() / double(count);
  require(std::isfinite(variance) && variance > 1e-10,
          "ica-train: the training images' feature maps are flat (variance " +
              std::to_string(variance) + "): nothing to learn filters from");
  FastIcaOptions ica;
  ica.components = std::min(options.components, dim);
  ica.seed = options.seed;
  FastIcaResult result = fastIca(samples, ica);

  IcaFilters filters;
  filters.patch_size = k;
  filters.unmixing = result.unmixing;
  filters.mean = result.mean;
  filters.trained_on = options.trained_on;
  // Response scale: the mean over training images of the raw Eq. 1 maximum.
  IcaIntegrator raw(filters);
  cv::Mat sm;
  double sum_of_maxima = 0;
  int images = 0;
  for (const SaliencyMaps& maps : training) {
    if (maps.saliency.rows < k || maps.saliency.cols < k) continue;
    raw.apply(maps.conspicuityMaps(), sm);
    double max_value = 0;
    cv::minMaxLoc(sm, nullptr, &max_value);
    sum_of_maxima += max_value;
    ++images;
  }
  filters.response_scale = std::max(1e-6, sum_of_maxima / std::max(1, images));
  if (diagnostics) *diagnostics = std::move(result);
  return filters;
}

}  // namespace smart
