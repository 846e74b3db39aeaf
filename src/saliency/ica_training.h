// ICA filter learning for Eq. 1: random k x k patches of the four conspicuity maps (I, O, S, C)
// of training images, FastICA on them, and the response scale that puts SM at about [0, 1].
// Input: SaliencyMaps of training images (any model with S); output: IcaFilters.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "saliency/fast_ica.h"
#include "saliency/ica_filters.h"
#include "saliency/saliency_maps.h"

namespace smart {

struct IcaTrainingOptions {
  int patch_size = 5;   // map pixels (20 input pixels at map scale 1/4)
  int components = 12;  // the bank's size: SM cost grows linearly with it
  int patches_per_image = 400;
  uint64_t seed = 1;       // patch positions and FastICA start
  std::string trained_on;  // written into the file
};

// Throws SmartError when there are too few patches (fewer than 2 x patch dimension).
IcaFilters trainIcaFilters(const std::vector<SaliencyMaps>& training,
                           const IcaTrainingOptions& options, FastIcaResult* diagnostics = nullptr);

}  // namespace smart
