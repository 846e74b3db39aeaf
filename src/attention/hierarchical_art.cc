#include "attention/hierarchical_art.h"

#include <string>

#include "core/error.h"

namespace smart {
namespace {

// Float sums of up to 8192 terms differ from exact ones by far less than this; pruning only
// below rho - slack keeps it sound when a coarse bound equals the fine match.
constexpr double kPruneSlack = 1e-4;

// |X ^ W| of one coarse column: the two smallest levels of the default patch (32 and 128 coded
// values) go through fixed-size maps, which Eigen unrolls; a dynamic-size reduction of so few
// values spends more time setting up than summing.
float coarseOverlap(const float* w, const float* x, Eigen::Index rows) {
  if (rows == 32)
    return Eigen::Map<const Eigen::Matrix<float, 32, 1>>(w)
        .cwiseMin(Eigen::Map<const Eigen::Matrix<float, 32, 1>>(x))
        .sum();
  if (rows == 128)
    return Eigen::Map<const Eigen::Matrix<float, 128, 1>>(w)
        .cwiseMin(Eigen::Map<const Eigen::Matrix<float, 128, 1>>(x))
        .sum();
  return Eigen::Map<const Eigen::VectorXf>(w, rows)
      .cwiseMin(Eigen::Map<const Eigen::VectorXf>(x, rows))
      .sum();
}

}  // namespace

void averagePool2x2(const float* in, int maps, int side, float* out) {
  const int half = side / 2;
  for (int m = 0; m < maps; ++m) {
    const float* map = in + static_cast<size_t>(m) * side * side;
    float* pooled = out + static_cast<size_t>(m) * half * half;
    for (int r = 0; r < half; ++r) {
      const float* row0 = map + 2 * r * side;
      const float* row1 = row0 + side;
      for (int c = 0; c < half; ++c)
        pooled[r * half + c] =
            0.25f * (row0[2 * c] + row0[2 * c + 1] + row1[2 * c] + row1[2 * c + 1]);
    }
  }
}

HierarchicalArt::HierarchicalArt(const PatchShape& shape, const FuzzyArtParams& params, int levels)
    : shape_(shape), levels_(levels), finest_(shape.size(), params) {
  require(shape.maps >= 1 && shape.side >= 1, "hierarchical ART: patch shape must be positive");
  require(levels >= 1 && levels <= kMaxLevels, "hierarchical ART: levels must be in [1, " +
                                                   std::to_string(kMaxLevels) + "], got " +
                                                   std::to_string(levels));
  require(shape.side % (1 << (levels - 1)) == 0,
          "hierarchical ART: patch side " + std::to_string(shape.side) + " cannot be halved " +
              std::to_string(levels - 1) + " times");
  for (int l = 1; l < levels_; ++l)
    coarse_weights_.emplace_back(2 * shape_.maps * sideAt(l) * sideAt(l), 0);
  learn_buffers_ = makeBuffers();
}

HierarchicalArt::QueryBuffers HierarchicalArt::makeBuffers() const {
  QueryBuffers b;
  for (int l = 0; l < levels_; ++l) b.coded.emplace_back(2 * shape_.maps * sideAt(l) * sideAt(l));
  b.candidates.reserve(categoryCount());
  b.survivors.reserve(categoryCount());
  return b;
}

void HierarchicalArt::encode(const Eigen::Ref<const Eigen::VectorXf>& patch,
                             QueryBuffers& b) const {
  require(patch.size() == shape_.size(),
          "hierarchical ART: patch has " + std::to_string(patch.size()) + " values, expected " +
              std::to_string(shape_.maps) + " maps of " + std::to_string(shape_.side) + "x" +
              std::to_string(shape_.side));
  require(patch.minCoeff() >= 0.0f && patch.maxCoeff() <= 1.0f,
          "hierarchical ART: patch values must lie in [0, 1]");
  if (static_cast<int>(b.coded.size()) != levels_) b = makeBuffers();
  complementCode(patch, b.coded[0]);
  // The coded vector is 2*maps maps (values, then complements); pooling both halves keeps
  // pooled complement = 1 - pooled value, so every level is complement-coded too.
  for (int l = 1; l < levels_; ++l)
    averagePool2x2(b.coded[l - 1].data(), 2 * shape_.maps, sideAt(l - 1), b.coded[l].data());
}

Resonance HierarchicalArt::classify(const Eigen::Ref<const Eigen::VectorXf>& patch,
                                    QueryBuffers& buffers) const {
  encode(patch, buffers);
  return classifyEncoded(buffers);
}

Resonance HierarchicalArt::classify(const Eigen::Ref<const Eigen::VectorXf>& patch) const {
  QueryBuffers buffers = makeBuffers();
  return classify(patch, buffers);
}

Resonance HierarchicalArt::classifyEncoded(QueryBuffers& b, double vigilance) const {
  const int n = categoryCount();
  const double rho = vigilance >= 0 ? vigilance : params().vigilance;
  b.visited.fill(0);
  b.candidates.clear();
  for (int j = 0; j < n; ++j) b.candidates.push_back(j);
  // From the top level down, keep the categories whose coarse match passes the vigilance:
  // the others cannot resonate at the finest level (the pooled match bounds the fine one).
  for (int l = levels_ - 1; l >= 1 && !b.candidates.empty(); --l) {
    const Eigen::MatrixXf& w = coarse_weights_[l - 1];
    const Eigen::VectorXf& x = b.coded[l];
    const double level_size = shape_.maps * sideAt(l) * sideAt(l);
    b.survivors.clear();
    for (int j : b.candidates)
      if (coarseOverlap(w.col(j).data(), x.data(), x.size()) / level_size >= rho - kPruneSlack)
        b.survivors.push_back(j);
    b.visited[l] = static_cast<int>(b.candidates.size());
    std::swap(b.candidates, b.survivors);
  }
  b.visited[0] = static_cast<int>(b.candidates.size());
  // Finest level <a>: Eqs. 2-3 exactly as the flat network computes them, in index order so
  // that ties go the same way.
  Resonance best;
  for (int j : b.candidates) finest_.offer(b.coded[0], j, rho, best);
  return best;
}

Resonance HierarchicalArt::learn(const Eigen::Ref<const Eigen::VectorXf>& patch) {
  Resonance r = classify(patch, learn_buffers_);
  const Eigen::VectorXf& x = learn_buffers_.coded[0];
  if (r.resonated()) {
    finest_.adapt(r.category, x);
    poolCategory(r.category);
    return r;
  }
  r.category = commitWeights(x);
  r.recruited = true;
  r.match = 1.0;
  r.choice = finest_.choice(finest_.inputSize(), r.category);
  return r;
}

int HierarchicalArt::commitWeights(const Eigen::Ref<const Eigen::VectorXf>& coded_weights) {
  const int j = finest_.commit(coded_weights);
  for (Eigen::MatrixXf& w : coarse_weights_)
    if (j >= w.cols())
      w.conservativeResize(Eigen::NoChange, std::max<Eigen::Index>(8, 2 * w.cols()));
  poolCategory(j);
  return j;
}

void HierarchicalArt::reserve(int categories) {
  finest_.reserve(categories);
  for (Eigen::MatrixXf& w : coarse_weights_)
    if (categories > w.cols()) w.conservativeResize(Eigen::NoChange, categories);
}

void HierarchicalArt::poolCategory(int j) {
  // Coarse weights are derived from the learned finest weights, never learned on their own, so
  // that each stays an upper bound of its category (pool(min(x, w)) <= min(pool x, pool w)).
  const float* finer = finest_.weight(j).data();
  for (int l = 1; l < levels_; ++l) {
    float* pooled = coarse_weights_[l - 1].col(j).data();
    averagePool2x2(finer, 2 * shape_.maps, sideAt(l - 1), pooled);
    finer = pooled;
  }
}

}  // namespace smart
