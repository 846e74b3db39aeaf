// SymmetryNetwork: a Fukushima-style (2005) network that responds on symmetry axes (Fig. 4).
// Input: rectified orientation responses (0/45/90/135 deg) at three successive pyramid levels
// s, s+1, s+2; output: the symmetry-axis map at level s. Layers in docs/SALIENCY.md.
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "saliency/feature_extraction.h"

namespace smart {

// The network's axes: symmetry about lines at 0, 45, 90, 135 degrees through each pixel.
inline constexpr int kSymmetryAxes = 4;
inline constexpr int kSymmetryScales = 3;  // the three successive pyramid levels

using OrientationMaps = std::array<cv::Mat, kOrientations>;

// The figure gate's contrast floor (intensity and opponency units): an axis whose inside differs
// from its flanks by less than this is at most half kept.
inline constexpr double kFigureGateContrast = 0.05;

class SymmetryNetwork {
 public:
  // level_s, level_s1, level_s2: |Gabor| maps (LevelFeatures::orientation) at levels s, s+1, s+2.
  // out: CV_32FC1 at level s, >= 0, large on axes with mirrored edges on both sides.
  // figure (optional): the level-s features (intensity, and red_green / blue_yellow when
  // figure_color). Given, each axis is gated by figure and ground: kept in proportion as its inside
  // (the axis point) differs from its two flanks (twice the edge offset out along the normal)
  // by more than the flanks differ from each other. An object's axis has a uniform ground on
  // both sides; an axis in the gap between two objects, or in a texture, has not.
  void compute(const OrientationMaps& level_s, const OrientationMaps& level_s1,
               const OrientationMaps& level_s2, cv::Mat& out, const LevelFeatures* figure = nullptr,
               bool figure_color = true);

 private:
  // Multiplies axis_map (one axis, one edge offset) by the gate from figure_padded_[0..channels).
  void gateByFigure(int channels, int axis, int offset, cv::Mat& axis_map);
  // Layer 2 (complex cells): each scale's orientation maps blurred, brought to level s and
  // padded by the largest offset so that shifted views need no bounds checks.
  std::array<OrientationMaps, kSymmetryScales> complex_;
  cv::Mat resized_, product_, axis_;
  // The figure gate's buffers: the level's channels padded by the largest flank offset, the
  // flank mean, the inside-flank contrast and the flank-flank difference summed over channels.
  std::array<cv::Mat, 3> figure_padded_;
  cv::Mat flank_mean_, difference_, contrast_, flank_difference_, gate_;
};

}  // namespace smart
