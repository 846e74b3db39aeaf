// PreferenceModulator: the saliency stage's RegionModulator backed by a PreferenceMemory: the
// scan path asks it for each candidate region; refused patterns sink, preferred ones rise.
// Input: an attended region's FeaturePatch (maps and colour). Output: the region's gain.
#pragma once

#include <array>

#include "attention/preference_memory.h"
#include "saliency/scan_path.h"

namespace smart {

// The fuzzy ART input of a region (what memories learn and recognise): seven 32x32 maps over the
// centre of the IOR disc, the square of kPreferenceCentreFraction of the disc's diameter around
// the peak (about the attended object's extent, not the mostly-background disc): the I, O, S, C
// conspicuity maps (from the FeaturePatch, upsampled 2x) and the r, g, b chromaticity of the
// image pixels (R / (R + G + B) ...; 1/3 each for black and grey images), all in [0, 1].
inline constexpr double kPreferenceCentreFraction = 0.4;
inline constexpr int kPreferenceInputMaps = 7;
inline constexpr int kPreferenceInputSize =
    kPreferenceInputMaps * kFeaturePatchSide * kFeaturePatchSide;
using PreferenceInput = std::array<float, kPreferenceInputSize>;

// The layout of preferenceInput(), which memories must have been learned on.
FeatureLayout saliencyFeatureLayout();
// Fills out with the region's ART input (see above). No allocation.
void preferenceInput(const AttendedRegion& region, const FeaturePatch& patch, PreferenceInput& out);
// The same as an Eigen vector view over out.
inline Eigen::Map<const Eigen::VectorXf> asVector(const PreferenceInput& input) {
  return {input.data(), kPreferenceInputSize};
}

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
  PreferenceInput input_{};
};

}  // namespace smart
