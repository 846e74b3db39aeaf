// Template matching for landmarks: zero-mean normalised cross-correlation (NCC) of a patch
// against an image window, with a sub-pixel peak. NCC is blind to the gain and offset
// differences between two cameras (the paper's "luminance effect"), which raw SAD is not.
#pragma once

#include <opencv2/core.hpp>

namespace smart {

struct TemplateMatch {
  cv::Point2d center;  // sub-pixel centre of the best match, image pixels (centres at integers)
  double score = -1;   // NCC at the peak, -1..1
  double second_score = -1;  // best NCC half a template or more from the peak: ambiguity
  bool found = false;        // false when the search window does not fit a template position
};

// Finds templ in image (both CV_8UC1, or both CV_8UC3: then the correlation runs over the three
// colour channels together, so a green patch does not match a blue one) around `predicted`,
// searching centres within +-search_x, +-search_y pixels. Peak refined by a parabola through
// the NCC at the best position and its neighbours along x and along y. Reuses `scratch`.
TemplateMatch matchTemplateNear(const cv::Mat& image, const cv::Mat& templ, cv::Point2d predicted,
                                int search_x, int search_y, cv::Mat& scratch);

// How well the square patch of half-size `half` at (rounded) `center` matches the image shifted
// by `shift` px: the larger NCC of the two shifts along x, and of the two along y. Near 1 along a
// direction the patch has no structure in (the height of a plain, shaded cylinder), where a match
// cannot localise it. {-1, -1} when the shifted patches do not fit in the image. Reuses scratch.
cv::Vec2d shiftedSelfNcc(const cv::Mat& image, cv::Point2d center, int half, int shift,
                         cv::Mat& scratch);

// The square patch of half-size `half` centred at (rounded) `center`, or an empty Mat when it
// does not fit inside the image. A header over image (no copy).
cv::Mat centeredPatch(const cv::Mat& image, cv::Point2d center, int half);

// The largest centred square patch of half-size at most `half` that fits inside the image, or
// an empty Mat when even half-size `min_half` does not fit.
cv::Mat fittedPatch(const cv::Mat& image, cv::Point2d center, int half, int min_half);

// Mean over channels of the standard deviation of a patch's values: too flat a patch cannot be
// localised.
double patchContrast(const cv::Mat& patch);

}  // namespace smart
