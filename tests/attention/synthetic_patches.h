// Synthetic feature patches for the attention tests and benchmarks. Output: patches of smooth
// random maps (a coarse grid of random values, bilinearly upsampled, like conspicuity maps),
// noisy copies of them (one object seen again) and uniform noise.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <random>

#include "attention/hierarchical_art.h"

namespace smart::testing {

class PatchSampler {
 public:
  explicit PatchSampler(uint64_t seed, PatchShape shape = {}) : rng_(seed), shape_(shape) {}

  Eigen::VectorXf uniform() {
    Eigen::VectorXf p(shape_.size());
    for (float& v : p) v = unit_(rng_);
    return p;
  }

  // Each map: a grid x grid lattice of uniform values, bilinearly interpolated to side x side.
  Eigen::VectorXf smooth(int grid = 4) {
    Eigen::VectorXf p(shape_.size());
    const int s = shape_.side;
    Eigen::MatrixXf lattice(grid, grid);
    for (int m = 0; m < shape_.maps; ++m) {
      for (int i = 0; i < grid * grid; ++i) lattice.data()[i] = unit_(rng_);
      for (int r = 0; r < s; ++r) {
        const double fy = (r + 0.5) / s * (grid - 1);
        const int y0 = std::min(static_cast<int>(fy), grid - 2);
        const double ty = fy - y0;
        for (int c = 0; c < s; ++c) {
          const double fx = (c + 0.5) / s * (grid - 1);
          const int x0 = std::min(static_cast<int>(fx), grid - 2);
          const double tx = fx - x0;
          const double top = (1 - tx) * lattice(y0, x0) + tx * lattice(y0, x0 + 1);
          const double bottom = (1 - tx) * lattice(y0 + 1, x0) + tx * lattice(y0 + 1, x0 + 1);
          p[(m * s + r) * s + c] = static_cast<float>((1 - ty) * top + ty * bottom);
        }
      }
    }
    return p;
  }

  // prototype + Gaussian noise of standard deviation sigma, clipped to [0, 1].
  Eigen::VectorXf noisyCopy(const Eigen::VectorXf& prototype, double sigma) {
    std::normal_distribution<float> noise(0.0f, static_cast<float>(sigma));
    Eigen::VectorXf p = prototype;
    for (float& v : p) v = std::clamp(v + noise(rng_), 0.0f, 1.0f);
    return p;
  }

  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
  std::uniform_real_distribution<float> unit_{0.0f, 1.0f};
  PatchShape shape_;
};

}  // namespace smart::testing
