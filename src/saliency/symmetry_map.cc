#include "saliency/symmetry_map.h"

#include <opencv2/imgproc.hpp>

namespace smart {
namespace {

// Offset (level-s pixels) from the axis to the two mirrored edge samples per scale: the coarser
// the orientation scale, the farther the edges (and the wider their blur), as in Fukushima's
// non-uniform blur that grows with the distance from the axis.
constexpr int kOffsets[kSymmetryScales] = {2, 4, 8};
constexpr int kPad = 8;              // the largest offset
constexpr int kFlankPad = 2 * kPad;  // the figure gate's largest flank offset
// Unit steps along each axis' normal: axis at 0 deg (horizontal) -> normal (0, 1); 90 deg
// (vertical) -> (1, 0); the diagonals -> (1, 1) and (1, -1). Diagonal offsets are d * sqrt(2).
constexpr int kNormalX[kSymmetryAxes] = {0, 1, 1, 1};
constexpr int kNormalY[kSymmetryAxes] = {1, 1, 0, -1};
// Edge orientation k (angle 45k) mirrored about axis a (angle 45a): 2a - k, modulo 4 (180 deg).
constexpr int mirrored(int axis, int orientation) { return ((2 * axis - orientation) % 4 + 4) % 4; }

}  // namespace

void SymmetryNetwork::gateByFigure(int channels, int axis, int offset, cv::Mat& axis_map) {
  const cv::Size size = axis_map.size();
  const int f = 2 * offset;  // the flanks: just outside the mirrored edges at +-offset
  const cv::Rect centre(kFlankPad, kFlankPad, size.width, size.height);
  const cv::Point out(f * kNormalX[axis], f * kNormalY[axis]);
  contrast_.create(size, CV_32FC1);
  contrast_.setTo(0);
  flank_difference_.create(size, CV_32FC1);
  flank_difference_.setTo(0);
  for (int i = 0; i < channels; ++i) {
    const cv::Mat& padded = figure_padded_[i];
    const cv::Mat plus = padded(centre + out), minus = padded(centre - out);
    cv::addWeighted(plus, 0.5, minus, 0.5, 0, flank_mean_);
    cv::absdiff(padded(centre), flank_mean_, difference_);
    cv::add(contrast_, difference_, contrast_);
    cv::absdiff(plus, minus, difference_);
    cv::add(flank_difference_, difference_, flank_difference_);
  }
  // gate = max(0, contrast - flank difference) / (contrast + floor), in [0, 1).
  cv::subtract(contrast_, flank_difference_, gate_);
  cv::max(gate_, 0.0, gate_);
  cv::add(contrast_, cv::Scalar(kFigureGateContrast), contrast_);
  cv::divide(gate_, contrast_, gate_);
  cv::multiply(axis_map, gate_, axis_map);
}

void SymmetryNetwork::compute(const OrientationMaps& level_s, const OrientationMaps& level_s1,
                              const OrientationMaps& level_s2, cv::Mat& out,
                              const LevelFeatures* figure, bool figure_color) {
  const cv::Size size = level_s[0].size();
  const std::array<const OrientationMaps*, kSymmetryScales> scales = {&level_s, &level_s1,
                                                                      &level_s2};
  // Layer 2: complex cells pool the simple cells (blur; the interpolation blurs the coarser ones).
  for (int j = 0; j < kSymmetryScales; ++j) {
    for (int k = 0; k < kOrientations; ++k) {
      if (j == 0)
        cv::GaussianBlur((*scales[j])[k], resized_, cv::Size(3, 3), 0.8, 0.8, cv::BORDER_REPLICATE);
      else
        cv::resize((*scales[j])[k], resized_, size, 0, 0, cv::INTER_LINEAR);
      cv::copyMakeBorder(resized_, complex_[j][k], kPad, kPad, kPad, kPad, cv::BORDER_REPLICATE);
    }
  }
  // The figure gate's channels, padded once for every flank offset.
  const int figure_channels = figure ? (figure_color ? 3 : 1) : 0;
  if (figure) {
    const cv::Mat* channels[3] = {&figure->intensity, &figure->red_green, &figure->blue_yellow};
    for (int i = 0; i < figure_channels; ++i)
      cv::copyMakeBorder(*channels[i], figure_padded_[i], kFlankPad, kFlankPad, kFlankPad,
                         kFlankPad, cv::BORDER_REPLICATE);
  }
  out.create(size, CV_32FC1);
  out.setTo(0);
  const cv::Rect centre(kPad, kPad, size.width, size.height);
  for (int j = 0; j < kSymmetryScales; ++j) {
    const OrientationMaps& c = complex_[j];
    const int d = kOffsets[j];
    for (int a = 0; a < kSymmetryAxes; ++a) {
      const cv::Rect plus = centre + cv::Point(d * kNormalX[a], d * kNormalY[a]);
      const cv::Rect minus = centre - cv::Point(d * kNormalX[a], d * kNormalY[a]);
      // Layer 3 (symmetry cells): an AND (geometric mean) of an edge on one side and its mirror
      // image on the other side, summed over the edge orientations.
      axis_.create(size, CV_32FC1);
      axis_.setTo(0);
      for (int k = 0; k < kOrientations; ++k) {
        cv::multiply(c[k](plus), c[mirrored(a, k)](minus), product_);
        cv::sqrt(product_, product_);
        cv::add(axis_, product_, axis_);
      }
      // Inhibition: an edge at the axis point itself, running along the axis or across it,
      // vetoes the axis. A straight contour is trivially mirror-symmetric about itself and
      // about every line across it; a symmetry axis of a shape runs through its inside.
      cv::subtract(axis_, c[a](centre), axis_);
      cv::subtract(axis_, c[(a + 2) % kOrientations](centre), axis_);
      cv::max(axis_, 0.0, axis_);
      if (figure_channels > 0) gateByFigure(figure_channels, a, d, axis_);
      // Layer 4: axes and scales add up into the symmetry-axis map.
      cv::add(out, axis_, out);
    }
  }
}

}  // namespace smart
