// SaliencyMapBuilder: the bottom-up static saliency map of paper section 2.2 (Figs. 3-5).
// Input: an 8-bit BGR or grey image; output: SaliencyMaps (I, C, O, S and SM at 1/4 scale).
#pragma once

#include <memory>
#include <opencv2/core.hpp>

#include "saliency/ica_filters.h"
#include "saliency/saliency_maps.h"
#include "saliency/saliency_params.h"

namespace smart {

class SaliencyMapBuilder {
 public:
  // For IcosIca, loads params.ica_filter_file (or the default file); throws SmartError when the
  // file is missing, corrupt or of another version.
  explicit SaliencyMapBuilder(const SaliencyParams& params);
  // Uses the given filters (IcosIca) instead of reading a file.
  SaliencyMapBuilder(const SaliencyParams& params, IcaFilters filters);
  ~SaliencyMapBuilder();
  SaliencyMapBuilder(SaliencyMapBuilder&&) noexcept;
  SaliencyMapBuilder& operator=(SaliencyMapBuilder&&) noexcept;
  SaliencyMapBuilder(const SaliencyMapBuilder&) = delete;
  SaliencyMapBuilder& operator=(const SaliencyMapBuilder&) = delete;

  const SaliencyParams& params() const;

  // Computes all maps of image (CV_8UC3 BGR or CV_8UC1 grey, kMinSaliencyImageSide to
  // kMaxSaliencyImagePixels) into out. Buffers are kept between calls: after the first call
  // at a given size neither the builder nor out allocates. Throws SmartError for bad input.
  void compute(const cv::Mat& bgr_or_gray, SaliencyMaps& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace smart
