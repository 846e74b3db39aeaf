// Zero-disparity region: once both eyes are verged on a landmark, the surface it lies on has no
// disparity, so the two images agree around the image centres while nearer and farther things
// do not. The connected region of agreement is "the converged region" that IOR masks.
#pragma once

#include <opencv2/core.hpp>

namespace smart {

struct ZeroDisparityParams {
  double window_fraction = 0.45;  // window side as a fraction of the image height
  int max_difference = 18;        // per-pixel colour difference (max over channels, 3x3 mean)
};

struct ZeroDisparityRegion {
  double radius_px = 0;  // farthest pixel of the region from the landmark
  cv::Point2d centroid;  // in the left image, pixel centres at integers
  double area_px = 0;
  bool valid = false;
};

class ZeroDisparityFilter {
 public:
  explicit ZeroDisparityFilter(const ZeroDisparityParams& params = {}) : params_(params) {}
  // left/right: CV_8UC3 images; at_left/at_right: the landmark in each (pixel centres at integers).
  ZeroDisparityRegion region(const cv::Mat& left, const cv::Mat& right, cv::Point2d at_left,
                             cv::Point2d at_right);

 private:
  ZeroDisparityParams params_;
  cv::Mat diff_, channel_max_, mask_;
};

}  // namespace smart
