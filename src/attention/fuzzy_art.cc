#include "attention/fuzzy_art.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "core/error.h"

namespace smart {

void FuzzyArtParams::validate() const {
  require(choice_alpha > 0,
          "fuzzy ART: choice_alpha must be > 0, got " + std::to_string(choice_alpha));
  require(vigilance >= 0 && vigilance <= 1,
          "fuzzy ART: vigilance must be in [0, 1], got " + std::to_string(vigilance));
  require(learning_rate > 0 && learning_rate <= 1,
          "fuzzy ART: learning_rate must be in (0, 1], got " + std::to_string(learning_rate));
}

void complementCode(const Eigen::Ref<const Eigen::VectorXf>& a, Eigen::Ref<Eigen::VectorXf> coded) {
  const Eigen::Index m = a.size();
  require(coded.size() == 2 * m, "complement coding: output has " + std::to_string(coded.size()) +
                                     " values, needs " + std::to_string(2 * m));
  coded.head(m) = a;
  coded.tail(m) = 1.0f - a.array();
}

FuzzyArt::FuzzyArt(int input_size, const FuzzyArtParams& params)
    : input_size_(input_size), params_(params) {
  require(input_size >= 1, "fuzzy ART: input size must be >= 1, got " + std::to_string(input_size));
  params_.validate();
  weights_.resize(codedSize(), 0);
}

void FuzzyArt::checkInput(const Eigen::Ref<const Eigen::VectorXf>& x) const {
  require(x.size() == codedSize(), "fuzzy ART: input has " + std::to_string(x.size()) +
                                       " values, the network takes " + std::to_string(codedSize()) +
                                       " (complement-coded)");
}

Resonance FuzzyArt::classify(const Eigen::Ref<const Eigen::VectorXf>& x) const {
  checkInput(x);
  Resonance best;
  for (int j = 0; j < count_; ++j) offer(x, j, params_.vigilance, best);
  return best;
}

std::vector<SearchStep> FuzzyArt::search(const Eigen::Ref<const Eigen::VectorXf>& x) const {
  checkInput(x);
  std::vector<SearchStep> steps(count_);
  for (int j = 0; j < count_; ++j) {
    const double o = overlap(x, j);
    steps[j] = {j, choice(o, j), match(o), match(o) < params_.vigilance};
  }
  // Order of choice; stable so that equal choices go to the lower index, as in classify().
  std::stable_sort(steps.begin(), steps.end(),
                   [](const SearchStep& a, const SearchStep& b) { return a.choice > b.choice; });
  const auto winner =
      std::find_if(steps.begin(), steps.end(), [](const SearchStep& s) { return !s.reset; });
  if (winner != steps.end()) steps.erase(winner + 1, steps.end());
  return steps;
}

Resonance FuzzyArt::learn(const Eigen::Ref<const Eigen::VectorXf>& x) {
  Resonance r = classify(x);
  if (r.resonated()) {
    adapt(r.category, x);
    return r;
  }
  // No committed category resonates: the uncommitted node (all ones) always does, match 1.
  r.category = commit(x);
  r.recruited = true;
  r.match = 1.0;
  r.choice = choice(input_size_, r.category);
  return r;
}

void FuzzyArt::adapt(int category, const Eigen::Ref<const Eigen::VectorXf>& x) {
  checkInput(x);
  require(category >= 0 && category < count_, "fuzzy ART: no category " + std::to_string(category) +
                                                  " (have " + std::to_string(count_) + ")");
  const float eta = static_cast<float>(params_.learning_rate);
  auto w = weights_.col(category);
  // Eq. 4 written as W - eta (W - X ^ W): the same value, but in floating point subtracting a
  // non-negative step can never raise a weight, while eta m + (1 - eta) W can round up by an ulp.
  w -= eta * (w - w.cwiseMin(x));
  norms_[category] = w.sum();
}

int FuzzyArt::commit(const Eigen::Ref<const Eigen::VectorXf>& w) {
  checkInput(w);
  require(w.size() == 0 || (w.minCoeff() >= 0.0f && w.maxCoeff() <= 1.0f),
          "fuzzy ART: category weights must lie in [0, 1]");
  if (count_ == weights_.cols()) {
    // Grow the capacity geometrically so that training n patterns copies O(n) columns in all.
    weights_.conservativeResize(Eigen::NoChange, std::max<Eigen::Index>(8, 2 * weights_.cols()));
  }
  weights_.col(count_) = w;
  norms_.push_back(w.sum());
  return count_++;
}

void FuzzyArt::reserve(int categories) {
  if (categories > weights_.cols()) weights_.conservativeResize(Eigen::NoChange, categories);
  norms_.reserve(categories);
}

}  // namespace smart
