#include "attention/preference_memory.h"

#include "core/error.h"

namespace smart {

std::string FeatureLayout::describe() const {
  std::string names;
  for (const std::string& n : map_names) names += (names.empty() ? "" : ",") + n;
  return names + " " + std::to_string(side) + "x" + std::to_string(side);
}

void PreferenceGainParams::validate() const {
  require(reinforcement >= 0,
          "preference gain: reinforcement must be >= 0, got " + std::to_string(reinforcement));
  require(inhibition >= 0 && inhibition <= 1,
          "preference gain: inhibition must be in [0, 1], got " + std::to_string(inhibition));
  require(preference_margin >= 0 && preference_margin < 1,
          "preference gain: preference_margin must be in [0, 1), got " +
              std::to_string(preference_margin));
  require(recognition_vigilance <= 1, "preference gain: recognition_vigilance must be <= 1, got " +
                                          std::to_string(recognition_vigilance));
}

PreferenceMemory::PreferenceMemory(const FeatureLayout& layout, const FuzzyArtParams& art,
                                   const PreferenceGainParams& gain)
    : layout_(layout), gain_(gain), preferred_(layout.shape(), art), refused_(layout.shape(), art) {
  require(!layout.map_names.empty(), "preference memory: feature layout names no map");
  gain_.validate();
}

HierarchicalArt& PreferenceMemory::memoryFor(Supervision s) {
  require(s != Supervision::Ignore, "preference memory: no memory for an ignored region");
  return s == Supervision::Prefer ? preferred_ : refused_;
}

Resonance PreferenceMemory::train(const Eigen::Ref<const Eigen::VectorXf>& patch, Supervision s) {
  if (s == Supervision::Ignore) return {};
  return memoryFor(s).learn(patch);
}

PreferenceVerdict PreferenceMemory::judge(const Eigen::Ref<const Eigen::VectorXf>& patch,
                                          HierarchicalArt::QueryBuffers& buffers) const {
  // Both memories share the patch shape: encode once, search twice.
  preferred_.encode(patch, buffers);
  PreferenceVerdict v;
  v.preferred = preferred_.classifyEncoded(buffers, gain_.recognition_vigilance);
  v.refused = refused_.classifyEncoded(buffers, gain_.recognition_vigilance);
  return v;
}

double PreferenceMemory::gain(const PreferenceVerdict& v) const {
  const double s_p = v.preferred.resonated() ? v.preferred.match : 0.0;
  const double s_r = v.refused.resonated() ? v.refused.match : 0.0;
  // A region may resonate with both memories (their patterns share much background), so which
  // memory is closer, and by how much, decides. With d = 1 - s the mismatch to each memory (1
  // when it does not resonate), the contrast 1 - d_p / d_r says how much closer the preferred
  // memory is (s_p when the refused memory does not resonate; 0 against a perfect refused match).
  // A contrast above the margin prefers, with a reinforcement in proportion to it, so that a
  // region barely nearer the preferred memory is not raised as much as a clear one; otherwise a
  // refused resonance refuses.
  const double contrast = s_r < 1.0 ? 1.0 - (1.0 - s_p) / (1.0 - s_r) : 0.0;
  if (s_p > 0 && contrast > gain_.preference_margin) return 1.0 + gain_.reinforcement * contrast;
  if (s_r > 0) return 1.0 - gain_.inhibition * s_r;
  return 1.0;
}

}  // namespace smart
