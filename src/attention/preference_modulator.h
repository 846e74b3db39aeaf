// PreferenceModulator: the saliency stage's RegionModulator backed by a PreferenceMemory: the
// scan path asks it for each candidate region; refused patterns sink, preferred ones rise.
// Input: an attended region's FeaturePatch (I, O, S, C, 32x32). Output: the region's gain.
#pragma once

#include "attention/preference_memory.h"
#include "saliency/scan_path.h"

namespace smart {

// The layout of the saliency stage's FeaturePatch, which memories must have been learned on.
FeatureLayout saliencyFeatureLayout();

class PreferenceModulator : public RegionModulator {
 public:
  // memory is not owned and must outlive the modulator; throws SmartError when its layout is
  // not saliencyFeatureLayout().
  explicit PreferenceModulator(const PreferenceMemory& memory);

  // PreferenceMemory::gain of the patch's verdict (see PreferenceGainParams). No allocation.
  double gain(const AttendedRegion& region, const FeaturePatch& patch) override;
  // The verdict behind the last gain() (for logs and pictures).
  const PreferenceVerdict& lastVerdict() const { return last_; }

 private:
  const PreferenceMemory& memory_;
  HierarchicalArt::QueryBuffers buffers_;
  PreferenceVerdict last_;
};

}  // namespace smart
