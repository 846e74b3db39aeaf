#include "calibration/view_collector.h"

#include <limits>

#include "core/error.h"

namespace smart {
namespace {

cv::Point2d cornerCentroid(const std::vector<cv::Point2f>& corners) {
  cv::Point2d sum(0, 0);
  for (const cv::Point2f& p : corners) sum += cv::Point2d(p);
  return corners.empty() ? sum : sum * (1.0 / corners.size());
}

}  // namespace

BoardViewCollector::BoardViewCollector(cv::Size image_size, const ViewCollectorOptions& options)
    : options_(options) {
  require(image_size.width > 0 && image_size.height > 0, "view collector: image size <= 0");
  require(options.views >= 1, "--views: expected at least 1");
  views_.image_size = image_size;
}

bool BoardViewCollector::wantsPairAt(double time_s) const {
  return !done() && (!last_kept_s_ || time_s - *last_kept_s_ >= options_.min_interval_s);
}

BoardViewCollector::Verdict BoardViewCollector::offer(
    double time_s, const std::optional<std::vector<cv::Point2f>>& left,
    const std::optional<std::vector<cv::Point2f>>& right) {
  ++views_.offered;
  if (!wantsPairAt(time_s)) return Verdict::kTooSoon;
  if (!left || !right) return Verdict::kNoBoard;
  const cv::Point2d centroid = cornerCentroid(*left);
  double shortest = std::numeric_limits<double>::infinity();
  for (const cv::Point2d& c : centroids_) shortest = std::min(shortest, cv::norm(centroid - c));
  last_shift_ = shortest / views_.image_size.width;
  if (last_shift_ <= options_.min_shift_fraction) return Verdict::kNotMoved;
  views_.left.push_back(*left);
  views_.right.push_back(*right);
  views_.names.push_back("view " + std::to_string(views_.left.size()) + " at " +
                         cv::format("%.1f", time_s) + " s");
  centroids_.push_back(centroid);
  last_kept_s_ = time_s;
  return Verdict::kKept;
}

}  // namespace smart
