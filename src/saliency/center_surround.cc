#include "saliency/center_surround.h"

#include <opencv2/imgproc.hpp>

namespace smart {

void CenterSurround::difference(const cv::Mat& center, const cv::Mat& surround, cv::Mat& out) {
  cv::resize(surround, resized_, center.size(), 0, 0, cv::INTER_LINEAR);
  cv::absdiff(center, resized_, out);
}

void CenterSurround::normalize(cv::Mat& map) {
  double max_value = 0;
  cv::minMaxLoc(map, nullptr, &max_value);
  if (max_value < kFlatMapMaximum) {
    map.setTo(0);
    return;
  }
  map.convertTo(map, CV_32F, 1.0 / max_value);
  // A local maximum is >= its 8 neighbours (those inside the map); checked by hand rather than
  // with cv::dilate, which allocates a filter engine on every call.
  double sum = 0;
  int count = 0;
  const int rows = map.rows, cols = map.cols;
  for (int y = 0; y < rows; ++y) {
    const float* m = map.ptr<float>(y);
    const float* up = map.ptr<float>(y > 0 ? y - 1 : y);
    const float* down = map.ptr<float>(y + 1 < rows ? y + 1 : y);
    for (int x = 0; x < cols; ++x) {
      const float v = m[x];
      // Pixels equal to the global maximum (a plateau of it included) are the winner itself.
      if (v < kLocalMaximumThreshold || v >= 0.9999f) continue;
      const int xl = x > 0 ? x - 1 : x, xr = x + 1 < cols ? x + 1 : x;
      if (v >= m[xl] && v >= m[xr] && v >= up[xl] && v >= up[x] && v >= up[xr] &&
          v >= down[xl] && v >= down[x] && v >= down[xr]) {
        sum += v;
        ++count;
      }
    }
  }
  const double others = count > 0 ? sum / count : 0.0;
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
