// Which live stereo pairs to keep for a calibration: the board seen in both images, some time
// after the last kept pair, and moved from every kept view. In: each grabbed pair's corners and
// time. Out: BoardViews of the kept pairs.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "calibration/stereo_calibration.h"

namespace smart {

struct ViewCollectorOptions {
  int views = 20;                    // pairs to keep
  double min_interval_s = 0.5;       // between two kept pairs
  double min_shift_fraction = 0.05;  // of the image width: the board's corner centroid (left
                                     // image) must have moved this far from every kept view
};

class BoardViewCollector {
 public:
  enum class Verdict { kKept, kNoBoard, kTooSoon, kNotMoved };

  BoardViewCollector(cv::Size image_size, const ViewCollectorOptions& options);

  // Whether a pair grabbed at time_s is worth looking at for the board at all (not too soon).
  bool wantsPairAt(double time_s) const;
  // Offers one pair's corners (nullopt where the board was not found); keeps it or says why not.
  // The board's colours of the pair just kept (BoardViews::addColours).
  void addColours(const cv::Mat& left_bgr, const cv::Mat& right_bgr,
                  const std::vector<cv::Point2f>& left, const std::vector<cv::Point2f>& right,
                  const ChessboardSpec& board) {
    views_.addColours(left_bgr, right_bgr, left, right, board);
  }
  Verdict offer(double time_s, const std::optional<std::vector<cv::Point2f>>& left,
                const std::optional<std::vector<cv::Point2f>>& right);
  bool done() const { return kept() >= options_.views; }
  int kept() const { return static_cast<int>(views_.left.size()); }
  // The board's smallest shift from a kept view in the last offered pair, fraction of the width.
  double lastShiftFraction() const { return last_shift_; }
  const BoardViews& views() const { return views_; }

 private:
  ViewCollectorOptions options_;
  BoardViews views_;
  std::vector<cv::Point2d> centroids_;
  std::optional<double> last_kept_s_;
  double last_shift_ = 0;
};

}  // namespace smart
