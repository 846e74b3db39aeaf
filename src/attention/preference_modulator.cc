#include "attention/preference_modulator.h"

#include "core/error.h"

namespace smart {

FeatureLayout saliencyFeatureLayout() { return {{"I", "O", "S", "C"}, kFeaturePatchSide}; }

PreferenceModulator::PreferenceModulator(const PreferenceMemory& memory)
    : memory_(memory), buffers_(memory.makeBuffers()) {
  require(memory.layout() == saliencyFeatureLayout(),
          "preference memory of feature layout " + memory.layout().describe() +
              ", the saliency stage's patches are " + saliencyFeatureLayout().describe());
}

double PreferenceModulator::gain(const AttendedRegion& region, const FeaturePatch& patch) {
  const Eigen::Map<const Eigen::VectorXf> features(patch.features.data(), kFeaturePatchSize);
  last_ = memory_.judge(features, buffers_);
  return memory_.gain(last_);
}

}  // namespace smart
