#include "saliency/center_surround.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace smart {

void attenuateBorders(cv::Mat& map, int border) {
  CV_Assert(map.type() == CV_32FC1);
  border = std::min({border, map.rows / 2, map.cols / 2});
  if (border <= 0) return;
  const auto ramp = [border](int i) { return static_cast<float>(i + 1) / (border + 1); };
  for (int y = 0; y < map.rows; ++y) {
    float* m = map.ptr<float>(y);
    const int from_edge = std::min(y, map.rows - 1 - y);
    if (from_edge < border) {
      const float w = ramp(from_edge);
      for (int x = 0; x < map.cols; ++x) m[x] *= w;
    }
    for (int i = 0; i < border; ++i) {
      m[i] *= ramp(i);
      m[map.cols - 1 - i] *= ramp(i);
    }
  }
}

void CenterSurround::difference(const cv::Mat& center, const cv::Mat& surround, cv::Mat& out) {
  cv::resize(surround, resized_, center.size(), 0, 0, cv::INTER_LINEAR);
  cv::absdiff(center, resized_, out);
  attenuateBorders(out,
                   static_cast<int>(std::lround(kBorderFraction * std::max(out.rows, out.cols))));
}

void CenterSurround::normalize(cv::Mat& map) {
  double max_value = 0;
  cv::minMaxLoc(map, nullptr, &max_value);
  if (max_value < kFlatMapMaximum) {
    map.setTo(0);
    return;
  }
  map.convertTo(map, CV_32F, 1.0 / max_value);
  // A local maximum is > its 4 neighbours before it in raster order and >= the 4 after it, so
  // that a plateau counts about once. Checked by hand rather than with cv::dilate, which
  // allocates a filter engine on every call.
  double sum = 0;
  int count = 0;
  const int rows = map.rows, cols = map.cols;
  for (int y = 0; y < rows; ++y) {
    const float* m = map.ptr<float>(y);
    const float* up = y > 0 ? map.ptr<float>(y - 1) : nullptr;
    const float* down = y + 1 < rows ? map.ptr<float>(y + 1) : nullptr;
    for (int x = 0; x < cols; ++x) {
      const float v = m[x];
      if (v < kLocalMaximumThreshold) continue;
      const bool has_left = x > 0, has_right = x + 1 < cols;
      bool is_max = !(has_left && m[x - 1] >= v) && !(has_right && m[x + 1] > v);
      if (is_max && up)
        is_max = up[x] < v && !(has_left && up[x - 1] >= v) && !(has_right && up[x + 1] >= v);
      if (is_max && down)
        is_max = down[x] <= v && !(has_left && down[x - 1] > v) && !(has_right && down[x + 1] > v);
      if (is_max) {
        sum += v;
        ++count;
      }
    }
  }
  // The global maximum (value 1) is one of the counted maxima; leave it out of the mean.
  const double others = count > 1 ? (sum - 1.0) / (count - 1) : 0.0;
  const double weight = (1.0 - others) * (1.0 - others);
  map.convertTo(map, CV_32F, weight);
}

void CenterSurround::addAtScale(const cv::Mat& map, cv::Mat& acc) {
  if (map.size() == acc.size()) {
    cv::add(acc, map, acc);
    return;
  }
  cv::resize(map, resized_, acc.size(), 0, 0, cv::INTER_LINEAR);
  cv::add(acc, resized_, acc);
}

}  // namespace smart
