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

// How strongly a resonance changes saliency. With s_p, s_r the matches (Eq. 3, in [rho, 1]) of
// the resonating preferred and refused categories (0 without resonance) and the contrast
// c = 1 - (1 - s_p) / (1 - s_r) (how much smaller the mismatch to the preferred memory is):
// gain = 1 + reinforcement * c when c > preference_margin; else 1 - inhibition * s_r when the
// refused memory resonates; else 1.
struct PreferenceGainParams {
  double reinforcement = 3.0;  // preferred, perfect match (c = 1): gain 4
  double inhibition = 0.95;    // refused, perfect match: gain 0.05
  // The contrast c a region needs to count as preferred: its mismatch to the preferred memory
  // below (1 - margin) times the refused one's. 0: whichever is closer (a tie refuses). Measured
  // in docs/ATTENTION.md (Table 2).
  double preference_margin = 0.15;
  // Vigilance of recognition (Eq. 3 when judging a region), below the learning vigilance:
  // learning keeps categories specific (about one per trained region), recognition accepts a
  // region as like one of them. Negative: the learning vigilance.
  double recognition_vigilance = 0.88;
  void validate() const;
};

struct PreferenceVerdict {
  Resonance preferred, refused;
};

// Fuzzy ART settings of a new preference memory: a learning vigilance high enough that a
// category stays about one trained region (the classes' patches share much background and
// differ by a few percent) and slow recoding (eta 0.3), so that no category is worn down to a
// fuzzy AND that every region contains. Recognition uses the lower recognition_vigilance.
// Measured in docs/ATTENTION.md.
inline constexpr FuzzyArtParams kPreferenceArtDefaults{
    .choice_alpha = 0.001, .vigilance = 0.97, .learning_rate = 0.3};

class PreferenceMemory {
 public:
  explicit PreferenceMemory(const FeatureLayout& layout = {},
                            const FuzzyArtParams& art = kPreferenceArtDefaults,
                            const PreferenceGainParams& gain = {});

  const FeatureLayout& layout() const { return layout_; }
  const FuzzyArtParams& artParams() const { return preferred_.params(); }
  const PreferenceGainParams& gainParams() const { return gain_; }
  // How the memory modulates (not stored in memory files: a configuration's); validated.
  void setGainParams(const PreferenceGainParams& gain) {
    gain.validate();
    gain_ = gain;
  }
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
