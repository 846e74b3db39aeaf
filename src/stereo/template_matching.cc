#include "stereo/template_matching.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace smart {
namespace {

// Vertex of the parabola through (-1, l), (0, c), (1, r), clamped to [-0.5, 0.5].
double parabolicOffset(double l, double c, double r) {
  const double denom = l - 2 * c + r;
  if (!(std::abs(denom) > 1e-12)) return 0;
  return std::clamp(0.5 * (l - r) / denom, -0.5, 0.5);
}

}  // namespace

cv::Mat centeredPatch(const cv::Mat& image, cv::Point2d center, int half) {
  const int cx = static_cast<int>(std::lround(center.x)),
            cy = static_cast<int>(std::lround(center.y));
  const cv::Rect r(cx - half, cy - half, 2 * half + 1, 2 * half + 1);
  if (r.x < 0 || r.y < 0 || r.x + r.width > image.cols || r.y + r.height > image.rows) return {};
  return image(r);
}

cv::Mat fittedPatch(const cv::Mat& image, cv::Point2d center, int half, int min_half) {
  const int cx = static_cast<int>(std::lround(center.x)),
            cy = static_cast<int>(std::lround(center.y));
  const int fit = std::min({half, cx, cy, image.cols - 1 - cx, image.rows - 1 - cy});
  if (fit < min_half) return {};
  return image(cv::Rect(cx - fit, cy - fit, 2 * fit + 1, 2 * fit + 1));
}

cv::Vec2d shiftedSelfNcc(const cv::Mat& image, cv::Point2d center, int half, int shift,
                         cv::Mat& scratch) {
  const cv::Mat patch = centeredPatch(image, center, half);
  const cv::Mat window = centeredPatch(image, center, half + shift);
  if (patch.empty() || window.empty() || shift < 1) return {-1, -1};
  cv::matchTemplate(window, patch, scratch, cv::TM_CCOEFF_NORMED);
  const int c = shift, e = 2 * shift;  // the unshifted patch sits at (c, c)
  const auto at = [&](int x, int y) { return static_cast<double>(scratch.at<float>(y, x)); };
  return {std::max(at(0, c), at(e, c)), std::max(at(c, 0), at(c, e))};
}

double patchContrast(const cv::Mat& patch) {
  cv::Scalar mean, stddev;
  cv::meanStdDev(patch, mean, stddev);
  double sum = 0;
  for (int c = 0; c < patch.channels(); ++c) sum += stddev[c];
  return sum / patch.channels();
}

TemplateMatch matchTemplateNear(const cv::Mat& image, const cv::Mat& templ, cv::Point2d predicted,
                                int search_x, int search_y, cv::Mat& scratch) {
  TemplateMatch m;
  const int tw = templ.cols, th = templ.rows;
  // Window of top-left corners whose centres lie within the search range, clipped to the image.
  const int x0 =
      std::max(0, static_cast<int>(std::lround(predicted.x - (tw - 1) / 2.0)) - search_x);
  const int y0 =
      std::max(0, static_cast<int>(std::lround(predicted.y - (th - 1) / 2.0)) - search_y);
  const int x1 = std::min(image.cols - tw,
                          static_cast<int>(std::lround(predicted.x - (tw - 1) / 2.0)) + search_x);
  const int y1 = std::min(image.rows - th,
                          static_cast<int>(std::lround(predicted.y - (th - 1) / 2.0)) + search_y);
  if (x1 < x0 || y1 < y0) return m;
  const cv::Mat window = image(cv::Rect(x0, y0, x1 - x0 + tw, y1 - y0 + th));
  cv::matchTemplate(window, templ, scratch, cv::TM_CCOEFF_NORMED);
  double best = 0;
  cv::Point at;
  cv::minMaxLoc(scratch, nullptr, &best, nullptr, &at);
  double dx = 0, dy = 0;
  if (at.x > 0 && at.x < scratch.cols - 1)
    dx =
        parabolicOffset(scratch.at<float>(at.y, at.x - 1), best, scratch.at<float>(at.y, at.x + 1));
  if (at.y > 0 && at.y < scratch.rows - 1)
    dy =
        parabolicOffset(scratch.at<float>(at.y - 1, at.x), best, scratch.at<float>(at.y + 1, at.x));
  m.center = {x0 + at.x + dx + (tw - 1) / 2.0, y0 + at.y + dy + (th - 1) / 2.0};
  // The runner-up at least half a template away: nearer positions overlap the peak's patch
  // and score high on any smooth surface without being another candidate.
  const int ex = std::max(2, tw / 2), ey = std::max(2, th / 2);
  float second = -1;
  for (int y = 0; y < scratch.rows; ++y) {
    const float* row = scratch.ptr<float>(y);
    for (int x = 0; x < scratch.cols; ++x)
      if ((std::abs(x - at.x) > ex || std::abs(y - at.y) > ey) && row[x] > second) second = row[x];
  }
  m.second_score = second;
  m.score = best;
  m.found = std::isfinite(best);
  return m;
}

}  // namespace smart
