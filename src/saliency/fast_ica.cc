#include "saliency/fast_ica.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>
#include <string>

#include "core/error.h"

namespace smart {
namespace {

// (W W^T)^(-1/2) W: the symmetric decorrelation that keeps the rows orthonormal.
Eigen::MatrixXd decorrelate(const Eigen::MatrixXd& w) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(w * w.transpose());
  const Eigen::VectorXd inv_sqrt = eig.eigenvalues().cwiseMax(1e-12).cwiseSqrt().cwiseInverse();
  return eig.eigenvectors() * inv_sqrt.asDiagonal() * eig.eigenvectors().transpose() * w;
}

}  // namespace

FastIcaResult fastIca(const Eigen::MatrixXf& samples, const FastIcaOptions& options) {
  const Eigen::Index dim = samples.rows(), n = samples.cols();
  const int m = options.components;
  require(n > dim, "fastIca: need more samples (" + std::to_string(n) + ") than dimensions (" +
                       std::to_string(dim) + ")");
  require(m >= 1 && m <= dim, "fastIca: components must be 1.." + std::to_string(dim));
  const Eigen::MatrixXd x = samples.cast<double>();
  const Eigen::VectorXd mean = x.rowwise().mean();
  const Eigen::MatrixXd centred = x.colwise() - mean;

  // PCA whitening onto the m leading components: z = K (x - mean), cov(z) = I.
  const Eigen::MatrixXd cov = centred * centred.transpose() / static_cast<double>(n);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
  Eigen::MatrixXd k(m, dim);
  for (int i = 0; i < m; ++i) {
    const Eigen::Index col = dim - 1 - i;  // eigenvalues ascend
    const double value = std::max(eig.eigenvalues()(col), 1e-12);
    k.row(i) = eig.eigenvectors().col(col).transpose() / std::sqrt(value);
  }
  const Eigen::MatrixXd z = k * centred;

  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd w(m, m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) w(i, j) = normal(rng);
  w = decorrelate(w);

  FastIcaResult result;
  for (int it = 0; it < options.max_iterations; ++it) {
    // Fixed point for G = log cosh: w+ = E{z g(w'z)} - E{g'(w'z)} w, g = tanh.
    const Eigen::MatrixXd y = w * z;
    const Eigen::MatrixXd g = y.array().tanh().matrix();
    const Eigen::VectorXd g_prime = (1.0 - g.array().square()).matrix().rowwise().mean();
    Eigen::MatrixXd w_new = g * z.transpose() / static_cast<double>(n) - g_prime.asDiagonal() * w;
    w_new = decorrelate(w_new);
    const double change = (1.0 - (w_new * w.transpose()).diagonal().array().abs()).abs().maxCoeff();
    w = w_new;
    result.iterations = it + 1;
    if (change < options.tolerance) {
      result.converged = true;
      break;
    }
  }
  result.unmixing = (w * k).cast<float>();
  result.mean = mean.cast<float>();
  return result;
}

}  // namespace smart
