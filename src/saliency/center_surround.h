// Centre-surround difference and normalisation (CSD&N) of Itti et al. 1998, used for every
// feature. Input: feature maps at two pyramid levels; output: |centre - surround| maps, N(.)
// normalised and added across scales at the common map scale.
#pragma once

#include <opencv2/core.hpp>

namespace smart {

// The centre levels c and surround offsets delta (s = c + delta): c in {2, 3}, delta in {2, 3},
// i.e. pairs (2,4) (2,5) (3,5) (3,6). Map scale = level 2 (1/4 of the input).
inline constexpr int kMapLevel = 2;
inline constexpr int kCenterLevels[] = {2, 3};
inline constexpr int kSurroundDeltas[] = {2, 3};
inline constexpr int kCoarsestSurround = 6;
// Levels 0 (input) .. 8. Features: intensity, colour and orientation at 2..6, orientation also
// at 7 and 8 as the coarser inputs of the symmetry network at level 6.
inline constexpr int kPyramidLevels = 9;

// Raw feature values below this everywhere mean "no structure": N(.) returns zeros instead of
// amplifying rounding noise to 1 (features are in units of the [0, 1] intensity).
inline constexpr float kFlatMapMaximum = 1e-3f;
// Local maxima below this fraction of the global maximum are not counted by N(.).
inline constexpr float kLocalMaximumThreshold = 0.05f;

// The border a difference map fades out over, as a fraction of its larger side (Itti's and
// Walther's reference implementations: 1/20). Filters near the border see padding, reflected or
// repeated pixels, not the scene: their differences there have fewer independent samples and
// peak more often, so without it a homogeneous texture's most salient spots sit on the border.
inline constexpr double kBorderFraction = 1.0 / 20;

// In place: rows and columns i = 0..border-1 from each side times (i + 1) / (border + 1), a
// linear ramp up to the unattenuated inside (a corner gets the product of both ramps).
void attenuateBorders(cv::Mat& map, int border);

class CenterSurround {
 public:
  // out = |center - surround interpolated to center's size| (Itti's across-scale difference),
  // its borders attenuated (attenuateBorders, kBorderFraction of the larger side).
  void difference(const cv::Mat& center, const cv::Mat& surround, cv::Mat& out);
  // Itti's N(.), in place: scale to [0, 1], multiply by (1 - m)^2, m = mean of the local maxima
  // other than the global one. Promotes maps with few strong peaks.
  void normalize(cv::Mat& map);
  // acc += map interpolated to acc's size (Itti's across-scale addition).
  void addAtScale(const cv::Mat& map, cv::Mat& acc);
  // acc += sum over the pairs (c, c + delta) of N(|F(c) - F(s)|), F(level) the feature at a
  // pyramid level (kCenterLevels, kSurroundDeltas); scratch holds each difference.
  template <typename Feature>
  void addAcrossScales(const Feature& feature, cv::Mat& scratch, cv::Mat& acc) {
    for (int c : kCenterLevels) {
      for (int delta : kSurroundDeltas) {
        difference(feature(c), feature(c + delta), scratch);
        normalize(scratch);
        addAtScale(scratch, acc);
      }
    }
  }

 private:
  cv::Mat resized_;
};

}  // namespace smart
