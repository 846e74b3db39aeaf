// FastICA (Hyvarinen 1999): symmetric fixed-point ICA with the log-cosh contrast, on Eigen.
// Input: samples as columns (dimension x count); output: the unmixing matrix and the mean.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace smart {

struct FastIcaOptions {
  int components = 12;  // independent components kept (<= dimension)
  int max_iterations = 300;
  double tolerance = 1e-5;  // stop when every w changes by less (1 - |<w_old, w_new>|)
  uint64_t seed = 1;        // the initial rotation; same seed, same result
};

struct FastIcaResult {
  Eigen::MatrixXf unmixing;  // components x dimension: s = unmixing * (x - mean)
  Eigen::VectorXf mean;
  int iterations = 0;
  bool converged = false;
};

// Centres, PCA-whitens to options.components dimensions and rotates to maximise non-Gaussianity.
// Throws SmartError when there are fewer samples than dimensions or too many components.
FastIcaResult fastIca(const Eigen::MatrixXf& samples, const FastIcaOptions& options);

}  // namespace smart
