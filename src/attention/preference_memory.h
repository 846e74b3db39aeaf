// PreferenceMemory: the low-level top-down attention of Fig. 6: two hierarchical fuzzy ART
// memories, of preferred and of refused patterns. Input: a region's patch of feature maps.
// Output: a gain for the region's saliency (> 1 reinforces, < 1 inhibits) and training.
#pragma once

#include <string>
#include <vector>

#include "attention/hierarchical_art.h"

namespace smart {

// Which feature maps a patch holds and in which order: recorded in memory files, so that a
// memory learned on other features is never applied to these.
struct FeatureLayout {
  std::vector<std::string> map_names = {"I", "O", "S", "C"};
  int side = 32;
  PatchShape shape() const { return {static_cast<int>(map_names.size()), side}; }
  std::string describe() const;  // "I,O,S,C 32x32"
  bool operator==(const FeatureLayout&) const = default;
};

// The supervisor's decision about one attended region.
enum class Supervision { Prefer, Refuse, Ignore };

// How strongly a resonance changes saliency. gain = (1 + reinforcement * s_p) * (1 - inhibition
// * s_r), where s is the resonating category's match (Eq. 3, in [rho, 1]) or 0 without resonance.
struct PreferenceGainParams {
  double reinforcement = 3.0;  // preferred, perfect match: gain 4
  double inhibition = 0.95;    // refused, perfect match: gain 0.05
  void validate() const;
};

struct PreferenceVerdict {
  Resonance preferred, refused;
};

class PreferenceMemory {
 public:
  explicit PreferenceMemory(const FeatureLayout& layout = {}, const FuzzyArtParams& art = {},
                            const PreferenceGainParams& gain = {});

  const FeatureLayout& layout() const { return layout_; }
  const FuzzyArtParams& artParams() const { return preferred_.params(); }
  const PreferenceGainParams& gainParams() const { return gain_; }
  const HierarchicalArt& preferred() const { return preferred_; }
  const HierarchicalArt& refused() const { return refused_; }
  HierarchicalArt& memoryFor(Supervision s);

  // Learns patch into the preferred or refused memory (Ignore learns nothing).
  Resonance train(const Eigen::Ref<const Eigen::VectorXf>& patch, Supervision s);
  // Both memories' resonance for patch; buffers are reused across calls (makeBuffers()).
  PreferenceVerdict judge(const Eigen::Ref<const Eigen::VectorXf>& patch,
                          HierarchicalArt::QueryBuffers& buffers) const;
  HierarchicalArt::QueryBuffers makeBuffers() const { return preferred_.makeBuffers(); }
  double gain(const PreferenceVerdict& verdict) const;

 private:
  FeatureLayout layout_;
  PreferenceGainParams gain_;
  HierarchicalArt preferred_, refused_;
};

}  // namespace smart
