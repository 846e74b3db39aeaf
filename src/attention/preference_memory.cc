#include "attention/preference_memory.h"

#include "core/error.h"

namespace smart {

std::string FeatureLayout::describe() const {
  std::string names;
  for (const std::string& n : map_names) names += (names.empty() ? "" : ",") + n;
  return names + " " + std::to_string(side) + "x" + std::to_string(side);
}

void PreferenceGainParams::validate() const {
  require(reinforcement >= 0, "preference gain: reinforcement must be >= 0, got " + std::to_string(reinforcement));
  require(inhibition >= 0 && inhibition <= 1,
          "preference gain: inhibition must be in [0, 1], got " + std::to_string(inhibition));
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
  // A region may resonate with both memories (their patterns share much background): the closer
  // memory decides, as a nearest-prototype choice between the two.
  if (s_r > s_p) return 1.0 - gain_.inhibition * s_r;
  if (s_p > s_r) return 1.0 + gain_.reinforcement * s_p;
  return 1.0;
}

}  // namespace smart
