// HierarchicalArt: the five-level fuzzy ART of Fig. 7 over a patch of feature maps. Input: a patch
// (maps x side x side values in [0,1]); levels above halve it by averaging (32, 16, 8, 4, 2).
// Output: exactly the flat network's resonance (Eqs. 2-3), searched from the top and pruned.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "attention/fuzzy_art.h"

namespace smart {

// The shape of a patch of feature maps: maps stacked one after the other, each side x side, row
// after row (the saliency stage's FeaturePatch: 4 maps, I, O, S, C, of 32 x 32).
struct PatchShape {
  int maps = 4;
  int side = 32;
  int size() const { return maps * side * side; }
  bool operator==(const PatchShape&) const = default;
};

// Halves every map of in (maps x side x side) by averaging 2x2 blocks into out.
void averagePool2x2(const float* in, int maps, int side, float* out);

class HierarchicalArt {
 public:
  static constexpr int kDefaultLevels = 5;  // Fig. 7: <a> 32x32 ... <e> 2x2
  static constexpr int kMaxLevels = 8;

  // Reused storage of one query: the coded input at every level and the surviving categories.
  struct QueryBuffers {
    std::vector<Eigen::VectorXf> coded;      // per level, finest first
    std::vector<int> candidates, survivors;  // categories still in the search
    std::array<int, kMaxLevels> visited{};   // categories compared at each level, last query
  };

  // Throws SmartError when side is not divisible by 2^(levels-1) or the parameters are bad.
  HierarchicalArt(const PatchShape& shape, const FuzzyArtParams& params,
                  int levels = kDefaultLevels);

  const PatchShape& shape() const { return shape_; }
  int levels() const { return levels_; }
  // Side of the maps at a level: level 0 is the finest (the input), levels() - 1 the top.
  int sideAt(int level) const { return shape_.side >> level; }
  int categoryCount() const { return finest_.categoryCount(); }
  const FuzzyArtParams& params() const { return finest_.params(); }
  // The lowest level <a>: the flat fuzzy ART whose categories the hierarchy indexes.
  const FuzzyArt& finest() const { return finest_; }

  QueryBuffers makeBuffers() const;
  // Fills buffers.coded[0] with the complement-coded patch and pools it up the levels.
  // Throws SmartError when the patch has the wrong size or a value outside [0, 1].
  void encode(const Eigen::Ref<const Eigen::VectorXf>& patch, QueryBuffers& buffers) const;
  // The resonance the flat network gives for patch, searched from the top level down: a category
  // goes down a level only while its coarse match (an upper bound of its fine match) passes the
  // vigilance. No allocation once buffers have grown to the memory's size.
  Resonance classify(const Eigen::Ref<const Eigen::VectorXf>& patch, QueryBuffers& buffers) const;
  Resonance classify(const Eigen::Ref<const Eigen::VectorXf>& patch) const;
  // classify() on a patch already encode()d into buffers, with the network's vigilance or, when
  // vigilance >= 0, with that one (a recognition vigilance other than the learning one).
  Resonance classifyEncoded(QueryBuffers& buffers, double vigilance = -1) const;

  // Eq. 4 on the resonating category or recruitment of a new one, then re-pooling of its coarse
  // weights.
  Resonance learn(const Eigen::Ref<const Eigen::VectorXf>& patch);
  // Commits a category with the given complement-coded finest weights (memory files); returns it.
  int commitWeights(const Eigen::Ref<const Eigen::VectorXf>& coded_weights);
  void reserve(int categories);

 private:
  void poolCategory(int category);

  PatchShape shape_;
  int levels_;
  FuzzyArt finest_;
  // Levels 1..levels-1: column j is category j's finest weights average-pooled to that level.
  // The pooled weights upper-bound the fine match: mean(min(x, w)) <= min(mean x, mean w).
  std::vector<Eigen::MatrixXf> coarse_weights_;
  QueryBuffers learn_buffers_;
};

}  // namespace smart
