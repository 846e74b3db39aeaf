// FuzzyArt: a flat fuzzy ART network (Carpenter et al. 1991; paper section 2.3, Eqs. 2-4).
// Input: a complement-coded vector X = [a, 1-a], a in [0,1]^M. Output: the resonating category.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace smart {

struct FuzzyArtParams {
  double choice_alpha = 0.001;  // alpha of Eq. 2: keeps the choice finite for small |W_j|
  double vigilance = 0.85;      // rho of Eq. 3: the least match that resonates, in [0, 1]
  double learning_rate = 1.0;   // eta of Eq. 4, in (0, 1]; 1 = fast learning
  // Throws SmartError naming the parameter that is out of range.
  void validate() const;
};

// The outcome of a search: the first category, in order of choice, whose match passes the
// vigilance (Eq. 3), or category = -1 when no committed category does.
struct Resonance {
  int category = -1;
  double choice = 0;       // y_J of Eq. 2
  double match = 0;        // |X ^ W_J| / |X| of Eq. 3
  bool recruited = false;  // learn() committed a new category for X
  bool resonated() const { return category >= 0; }
};

// One step of the search: a category in order of choice and whether the vigilance reset it.
struct SearchStep {
  int category = 0;
  double choice = 0;
  double match = 0;
  bool reset = false;
};

// X = [a, 1 - a] (complement coding): |X| = M for every a, which keeps Eq. 3 normalised.
void complementCode(const Eigen::Ref<const Eigen::VectorXf>& a, Eigen::Ref<Eigen::VectorXf> coded);

class FuzzyArt {
 public:
  // input_size = M, the length of a before complement coding. Throws SmartError for M < 1 or
  // bad parameters.
  FuzzyArt(int input_size, const FuzzyArtParams& params);

  int inputSize() const { return input_size_; }
  int codedSize() const { return 2 * input_size_; }
  int categoryCount() const { return count_; }
  const FuzzyArtParams& params() const { return params_; }
  // Weights of the committed categories, one column each (codedSize() rows).
  Eigen::Block<const Eigen::MatrixXf, Eigen::Dynamic, Eigen::Dynamic, true> weights() const {
    return weights_.leftCols(count_);
  }
  const Eigen::MatrixXf::ConstColXpr weight(int category) const { return weights_.col(category); }

  // The resonating category for coded input x without learning: the one of highest choice
  // (Eq. 2) among those that pass the vigilance (Eq. 3). Equivalent to the search of search():
  // every category of higher choice was reset. Ties go to the lower index. One pass, no allocation.
  Resonance classify(const Eigen::Ref<const Eigen::VectorXf>& x) const;
  // The search as the paper tells it: committed categories in order of choice, each reset until
  // one resonates (that one ends the list). For tests and explanations; it allocates.
  std::vector<SearchStep> search(const Eigen::Ref<const Eigen::VectorXf>& x) const;

  // Search, then Eq. 4 on the resonating category, or recruitment of an uncommitted one when
  // none resonates. Returns what happened (category is the learned or new one).
  Resonance learn(const Eigen::Ref<const Eigen::VectorXf>& x);
  // Eq. 4 on one category: W_J = eta (X ^ W_J) + (1 - eta) W_J.
  void adapt(int category, const Eigen::Ref<const Eigen::VectorXf>& x);
  // Commits a new category with weights w (fast commitment: w = X for a new pattern); returns
  // its index. Throws SmartError when w has the wrong length or values outside [0, 1].
  int commit(const Eigen::Ref<const Eigen::VectorXf>& w);
  // Room for this many categories without reallocating (large memories, benchmarks).
  void reserve(int categories);

  // Eq. 2 and Eq. 3 from the overlap |X ^ W_j| of category j.
  double choice(double overlap, int category) const {
    return overlap / (params_.choice_alpha + norms_[category]);
  }
  double match(double overlap) const { return overlap / input_size_; }
  // |X ^ W_j|: component-wise min, then sum (vectorised by Eigen).
  float overlap(const Eigen::Ref<const Eigen::VectorXf>& x, int category) const {
    return weights_.col(category).cwiseMin(x).sum();
  }
  // One step of classify(): if category passes the vigilance (Eq. 3) with a higher choice
  // (Eq. 2) than best, it becomes best. Offered in increasing index order, ties keep the lower.
  void offer(const Eigen::Ref<const Eigen::VectorXf>& x, int category, double vigilance,
             Resonance& best) const {
    const double o = overlap(x, category);
    if (match(o) < vigilance) return;  // the search would reset this category
    const double t = choice(o, category);
    if (!best.resonated() || t > best.choice) best = {category, t, match(o), false};
  }

 private:
  void checkInput(const Eigen::Ref<const Eigen::VectorXf>& x) const;

  int input_size_;
  FuzzyArtParams params_;
  Eigen::MatrixXf weights_;    // codedSize() x capacity; the first count_ columns are committed
  std::vector<double> norms_;  // |W_j|, kept with the weights so that Eq. 2 costs one pass
  int count_ = 0;
};

}  // namespace smart
