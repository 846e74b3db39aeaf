// BlobLocalizer: finds the uniformly coloured region (an object's face) around a seed pixel by
// flood fill with a floating colour range and returns its sub-pixel centroid. Plain objects have
// no texture for correlation, but their silhouettes localise them to a fraction of a pixel.
#pragma once

#include <opencv2/core.hpp>

namespace smart {

struct BlobParams {
  int step_tolerance = 8;   // colour difference allowed between neighbouring pixels (floating)
  double min_area_px = 25;  // smaller: too few pixels for a reliable centroid
  double max_area_fraction = 0.08;  // larger share of the image: background (wall, floor, sky)
};

struct Blob {
  cv::Point2d centroid;  // pixel centres at integers
  double area = 0;       // pixels
  cv::Rect box;
  cv::Scalar mean_color;  // BGR
  bool valid = false;     // a compact region that does not touch the image border
};

class BlobLocalizer {
 public:
  explicit BlobLocalizer(const BlobParams& params = {}) : params_(params) {}
  // The blob of bgr (CV_8UC3) containing seed; reuses its mask buffer between calls.
  Blob find(const cv::Mat& bgr, cv::Point2d seed);

 private:
  BlobParams params_;
  cv::Mat mask_;
};

// Whether two blobs look like the same face: areas within a factor and mean colours close.
bool blobsAgree(const Blob& a, const Blob& b, double max_area_ratio = 1.6,
                double max_color_distance = 30);

}  // namespace smart
