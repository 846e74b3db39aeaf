#include "saliency/saliency_map_builder.h"

#include <array>
#include <opencv2/imgproc.hpp>
#include <string>

#include "core/error.h"
#include "saliency/center_surround.h"
#include "saliency/feature_extraction.h"
#include "saliency/gaussian_pyramid.h"
#include "saliency/ica_integration.h"
#include "saliency/symmetry_map.h"

namespace smart {

struct SaliencyMapBuilder::Impl {
  SaliencyParams params;
  IcaIntegrator ica;
  FeatureExtractor extractor;
  CenterSurround csdn;
  SymmetryNetwork symmetry_network;
  cv::Mat level1_u8, level2_u8, level2;  // level 2 (1/4), the base of the float pyramid
  GaussianPyramid pyramid;               // pyramid[i] = level i + 2
  std::array<LevelFeatures, kPyramidLevels> features;  // indexed by level; 0 unused
  std::array<cv::Mat, kPyramidLevels> symmetry;        // symmetry-axis maps, levels 2..6
  cv::Mat difference, orientation_sum;

  // Itti's conspicuity: N(sum over (c, s) of N(|F(c) - F(s)|)) at map scale, into out.
  template <typename Feature>
  void conspicuity(const Feature& feature, cv::Mat& out, bool normalize_result = true) {
    out.create(features[kMapLevel].intensity.size(), CV_32FC1);
    out.setTo(0);
    csdn.addAcrossScales(feature, difference, out);
    if (normalize_result) csdn.normalize(out);
  }

  void compute(const cv::Mat& image, SaliencyMaps& out);
};

namespace {

void checkImage(const cv::Mat& image) {
  require(!image.empty(), "saliency: the image is empty");
  require(image.type() == CV_8UC3 || image.type() == CV_8UC1,
          "saliency: image must be 8-bit BGR or grey (CV_8UC3 or CV_8UC1), got type " +
              std::to_string(image.type()));
  require(image.cols >= kMinSaliencyImageSide && image.rows >= kMinSaliencyImageSide,
          "saliency: image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
              ", needs at least " + std::to_string(kMinSaliencyImageSide) + " pixels on a side");
  require(static_cast<long>(image.cols) * image.rows <= kMaxSaliencyImagePixels,
          "saliency: image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
              ", larger than the limit of " + std::to_string(kMaxSaliencyImagePixels) + " pixels");
}

}  // namespace

void SaliencyMapBuilder::Impl::compute(const cv::Mat& image, SaliencyMaps& out) {
  checkImage(image);
  const bool with_symmetry = params.model != SaliencyModel::Ico;
  // Levels 0 and 1 are never feature scales: pyrDown in 8 bits, then float from level 2 on
  // (16x fewer pixels to convert than the input).
  cv::pyrDown(image, level1_u8, cv::Size((image.cols + 1) / 2, (image.rows + 1) / 2));
  cv::pyrDown(level1_u8, level2_u8, cv::Size((level1_u8.cols + 1) / 2, (level1_u8.rows + 1) / 2));
  level2_u8.convertTo(level2, CV_32F, 1.0 / 255);
  pyramid.build(level2, kPyramidLevels - kMapLevel);
  const bool color = image.channels() == 3;
  for (int level = kMapLevel; level < kPyramidLevels; ++level) {
    // Levels 7 and 8 only feed the symmetry network's three-scale window.
    const bool feature_scale = level <= kCoarsestSurround;
    extractor.compute(pyramid[level - kMapLevel], features[level], color && feature_scale,
                      feature_scale || with_symmetry);
  }

  conspicuity([&](int l) -> const cv::Mat& { return features[l].intensity; }, out.intensity);

  if (color) {
    conspicuity([&](int l) -> const cv::Mat& { return features[l].red_green; }, out.color, false);
    conspicuity([&](int l) -> const cv::Mat& { return features[l].blue_yellow; }, orientation_sum,
                false);
    cv::add(out.color, orientation_sum, out.color);  // C = N(N(RG) + N(BY)), Itti's colour map
    csdn.normalize(out.color);
  } else {
    out.color.create(features[kMapLevel].intensity.size(), CV_32FC1);
    out.color.setTo(0);
  }

  out.orientation.create(features[kMapLevel].intensity.size(), CV_32FC1);
  out.orientation.setTo(0);
  for (int k = 0; k < kOrientations; ++k) {
    conspicuity([&](int l) -> const cv::Mat& { return features[l].orientation[k]; },
                orientation_sum);
    cv::add(out.orientation, orientation_sum, out.orientation);
  }
  csdn.normalize(out.orientation);

  if (with_symmetry) {
    for (int s = kMapLevel; s <= kCoarsestSurround; ++s)
      symmetry_network.compute(features[s].orientation, features[s + 1].orientation,
                               features[s + 2].orientation, symmetry[s],
                               params.symmetry_figure_gate ? &features[s] : nullptr, color);
    conspicuity([&](int l) -> const cv::Mat& { return symmetry[l]; }, out.symmetry);
  } else {
    out.symmetry.create(out.intensity.size(), CV_32FC1);
    out.symmetry.setTo(0);
  }

  switch (params.model) {
    case SaliencyModel::Ico:
      cv::addWeighted(out.intensity, 1.0 / 3, out.color, 1.0 / 3, 0, out.saliency);
      cv::scaleAdd(out.orientation, 1.0 / 3, out.saliency, out.saliency);
      break;
    case SaliencyModel::Icos:
      cv::addWeighted(out.intensity, 0.25, out.color, 0.25, 0, out.saliency);
      cv::scaleAdd(out.orientation, 0.25, out.saliency, out.saliency);
      cv::scaleAdd(out.symmetry, 0.25, out.saliency, out.saliency);
      break;
    case SaliencyModel::IcosIca:
      ica.apply(out.conspicuityMaps(), out.saliency);
      break;
  }
  out.model = params.model;
  out.image_size = image.size();
  out.image = image;
}

SaliencyMapBuilder::SaliencyMapBuilder(const SaliencyParams& params)
    : impl_(std::make_unique<Impl>()) {
  impl_->params = params;
  if (params.model == SaliencyModel::IcosIca) {
    const auto file =
        params.ica_filter_file.empty() ? defaultIcaFilterFile() : params.ica_filter_file;
    impl_->ica = IcaIntegrator(readIcaFilters(file));
  }
}

SaliencyMapBuilder::SaliencyMapBuilder(const SaliencyParams& params, IcaFilters filters)
    : impl_(std::make_unique<Impl>()) {
  impl_->params = params;
  if (params.model == SaliencyModel::IcosIca) impl_->ica = IcaIntegrator(std::move(filters));
}

SaliencyMapBuilder::~SaliencyMapBuilder() = default;
SaliencyMapBuilder::SaliencyMapBuilder(SaliencyMapBuilder&&) noexcept = default;
SaliencyMapBuilder& SaliencyMapBuilder::operator=(SaliencyMapBuilder&&) noexcept = default;

const SaliencyParams& SaliencyMapBuilder::params() const { return impl_->params; }

void SaliencyMapBuilder::compute(const cv::Mat& bgr_or_gray, SaliencyMaps& out) {
  impl_->compute(bgr_or_gray, out);
}

}  // namespace smart
