#include "stereo/zero_disparity.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace smart {

ZeroDisparityRegion ZeroDisparityFilter::region(const cv::Mat& left, const cv::Mat& right,
                                                cv::Point2d at_left, cv::Point2d at_right) {
  ZeroDisparityRegion out;
  const int half = static_cast<int>(std::lround(0.5 * params_.window_fraction * left.rows));
  const cv::Point cl(static_cast<int>(std::lround(at_left.x)),
                     static_cast<int>(std::lround(at_left.y)));
  const cv::Point cr(static_cast<int>(std::lround(at_right.x)),
                     static_cast<int>(std::lround(at_right.y)));
  // The largest window around both landmarks that fits in both images.
  const int h = std::min({half, cl.x, cl.y, left.cols - 1 - cl.x, left.rows - 1 - cl.y, cr.x, cr.y,
                          right.cols - 1 - cr.x, right.rows - 1 - cr.y});
  if (h < 4) return out;
  const cv::Rect wl(cl.x - h, cl.y - h, 2 * h + 1, 2 * h + 1),
      wr(cr.x - h, cr.y - h, 2 * h + 1, 2 * h + 1);
  cv::absdiff(left(wl), right(wr), diff_);
  cv::blur(diff_, diff_, {3, 3});
  channel_max_.create(diff_.size(), CV_8UC1);
  for (int y = 0; y < diff_.rows; ++y) {
    const cv::Vec3b* d = diff_.ptr<cv::Vec3b>(y);
    uint8_t* m = channel_max_.ptr<uint8_t>(y);
    for (int x = 0; x < diff_.cols; ++x) m[x] = std::max({d[x][0], d[x][1], d[x][2]});
  }
  // The agreeing pixels connected to the centre.
  mask_.create(channel_max_.rows + 2, channel_max_.cols + 2, CV_8UC1);
  mask_.setTo(0);
  cv::Mat agree;
  cv::threshold(channel_max_, agree, params_.max_difference, 255, cv::THRESH_BINARY_INV);
  if (agree.at<uint8_t>(h, h) == 0) return out;
  cv::Rect box;
  const int area =
      cv::floodFill(agree, mask_, {h, h}, cv::Scalar(), &box, cv::Scalar(0), cv::Scalar(0),
                    4 | (255 << 8) | cv::FLOODFILL_MASK_ONLY | cv::FLOODFILL_FIXED_RANGE);
  if (area <= 0) return out;
  double r2 = 0, sx = 0, sy = 0;
  for (int y = box.y; y < box.y + box.height; ++y) {
    const uint8_t* m = mask_.ptr<uint8_t>(y + 1) + 1;
    for (int x = box.x; x < box.x + box.width; ++x) {
      if (!m[x]) continue;
      r2 = std::max(r2, double((x - h) * (x - h) + (y - h) * (y - h)));
      sx += x;
      sy += y;
    }
  }
  out.area_px = area;
  out.radius_px = std::sqrt(r2);
  out.centroid = {cl.x - h + sx / area, cl.y - h + sy / area};
  out.valid = true;
  return out;
}

}  // namespace smart
